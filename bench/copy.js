// npm run bench:copy: how a view on the page's shared context is best shown on
// its own canvas (tests/pages/bench-copy.html): a blit and a 2D drawImage, or
// an OffscreenCanvas's transferToImageBitmap into an ImageBitmapRenderingContext.
// Both methods take turns frame by frame in one Chromium, so the machine's
// noise hits them alike. Prints the medians and their ratio.

import { launchChrome } from '../tests/browser/chrome.js';
import { startServer } from '../tests/browser/server.js';

const CASES = [[8, 400, 300], [8, 400, 300, true], [1, 960, 540], [1, 1920, 1080]];
const FRAMES = Number(process.env.BENCH_FRAMES ?? 31);

const { server, url } = await startServer();
const { browser } = await launchChrome();
try {
  console.log('| views × size | 2D copy: ms a frame (the calls, waited for) | bitmap transfer: ms a frame (the calls, waited for) | transfer / copy (the calls) |');
  console.log('| --- | ---: | ---: | ---: |');
  for (const [count, width, height, mixed = false] of CASES) {
    const page = await browser.newPage();
    page.on('pageerror', (error) => console.error('page error:', error.message));
    await page.setViewport({ width: 1920, height: 1200 });
    await page.goto(`${url}/tests/pages/bench-copy.html`);
    await page.waitForFunction('window.harnessReady === true');
    const r = await page.evaluate((n, w, h, f, m) => window.timeCopies(n, w, h, f, m), count, width, height, FRAMES, mixed);
    const cell = (m) => `${m.frameMs.toFixed(1)} (${m.callMs.toFixed(1)})`;
    console.log(`| ${count} × ${width}×${height}${mixed ? ' and 480×270' : ''} | ${cell(r['2d'])} | ${cell(r.bitmap)} | ${(r.bitmap.callMs / r['2d'].callMs).toFixed(2)} |`);
    await page.close();
  }
} finally {
  await browser.close();
  server.close();
}
