// The frame benches' shared part (bench/sky.js, bench/horizon.js): a test server and a
// Chromium on SwiftShader with tests/pages/bench-sky.html loaded, and each variant drawn
// twice, after a camera move ('moved': every ray marched) and at rest ('still': a re-shade),
// one frame of each in turn, so that the machine's noise hits them alike.

import { launchChrome } from '../tests/browser/chrome.js';
import { startServer } from '../tests/browser/server.js';

export const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/**
 * Times `variants` ({ name: { module, options } }) at width × height for `rounds` rounds.
 * Returns { 'name/mode': { name, mode, frameMs (median), times, kinds (stats.frameKind seen after the first round) } }.
 */
export async function timeVariants(variants, { width, height }, rounds) {
  const { server, url } = await startServer();
  const { browser } = await launchChrome();
  try {
    const page = await browser.newPage();
    page.on('pageerror', (error) => console.error('page error:', error.message));
    await page.goto(`${url}/tests/pages/bench-sky.html`);
    await page.waitForFunction('window.harnessReady === true');
    const rows = {};
    for (const [name, v] of Object.entries(variants)) {
      for (const mode of ['moved', 'still']) {
        const made = await page.evaluate((n, m, w, h, o) => window.makeRenderer(n, m, w, h, o), `${name}/${mode}`, v.module, width, height, v.options);
        rows[`${name}/${mode}`] = { name, mode, ...made, times: [], kinds: new Set() };
      }
    }
    for (let round = 0; round < rounds; round++) {
      for (const row of Object.values(rows)) {
        const frame = await page.evaluate((n, m) => window.timeFrame(n, m), `${row.name}/${row.mode}`, row.mode);
        row.times.push(frame.ms);
        if (round > 0) row.kinds.add(frame.kind);
      }
    }
    await page.evaluate(() => window.disposeAll());
    for (const row of Object.values(rows)) Object.assign(row, { frameMs: median(row.times), kinds: [...row.kinds] });
    return rows;
  } finally {
    await browser.close();
    server.close();
  }
}
