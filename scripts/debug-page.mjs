// node scripts/debug-page.mjs /tests/pages/x.html "expression": evaluate in a page, print console output and the result.
import { launchChrome } from '../tests/browser/chrome.js';
import { startServer } from '../tests/browser/server.js';

const [pagePath, expression] = process.argv.slice(2);
const { server, url } = await startServer();
const { browser } = await launchChrome();
const page = await browser.newPage();
page.on('console', (m) => console.log('console:', m.text()));
page.on('pageerror', (e) => console.log('pageerror:', e.message));
await page.goto(`${url}${pagePath}`);
await page.waitForFunction('window.harnessReady === true');
try {
  console.log(JSON.stringify(await Promise.race([page.evaluate(expression), new Promise((_, no) => setTimeout(() => no(new Error('timeout')), 20000))])));
} catch (error) {
  console.log('error:', error.message);
}
await browser.close();
server.close();
