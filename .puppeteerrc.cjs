// The tests use a system Chromium (CHROME_PATH or /usr/bin/chromium; see
// tests/browser/chrome.js), so installing puppeteer never needs the network
// beyond the npm registry.
module.exports = { skipDownload: true };
