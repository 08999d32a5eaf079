// npm run bench:budget: what a frame costs at the internal scales a memory
// budget asks for (src/gl/page/memoryBudget.js): the default scene at 960×540,
// marched (the camera tilting a little every frame) and re-shaded (the disk
// turning), at full scale and at 0.5 and 0.35, each renderer given the budget
// that leaves its geometry targets room for that scale. The three take turns
// frame by frame in one Chromium, so the machine's noise hits them alike; each
// frame is timed to completion (render() reads a pixel back). Prints medians
// and their ratios to full scale.

import { launchChrome } from '../tests/browser/chrome.js';
import { startServer } from '../tests/browser/server.js';

const ROUNDS = Number(process.env.BENCH_FRAMES ?? 9);
const [WIDTH, HEIGHT] = [960, 540];
const SCALES = [1, 0.5, Math.SQRT1_2 / 2];

const { server, url } = await startServer();
const { browser } = await launchChrome();
try {
  const page = await browser.newPage();
  page.on('pageerror', (error) => console.error('page error:', error.message));
  await page.goto(`${url}/tests/pages/split.html`);
  await page.waitForFunction('window.harnessReady === true');
  const rows = await page.evaluate(async (width, height, scales, rounds) => {
    const lib = await import('/dist/lib/black-hole.js');
    const canvas = () => Object.assign(document.createElement('canvas'), { width, height });
    const at = (inclination) => ({ camera: { position: [0, 20 * Math.cos((inclination * Math.PI) / 180), 20 * Math.sin((inclination * Math.PI) / 180)], fov: 45 } });
    const probe = lib.createBlackHole(canvas(), { time: 0, ...at(85) });
    await probe.ready;
    probe.render();
    const textures = probe.stats.bytesHeld - width * height * 72;
    probe.dispose();
    const renderers = [];
    for (const scale of scales) {
      const memoryBudget = scale === 1 ? null : (textures + width * height * (64 * scale * scale + 8) * 1.01) / 2 ** 20;
      const r = lib.createBlackHole(canvas(), { time: 0, memoryBudget, ...at(85) });
      for (let i = 0; i < 2; i++) {
        await r.ready;
        r.render(); // the first frame bakes the textures the budget counts: the second is at its scale
      }
      renderers.push({ r, scale, march: [], reshade: [] });
    }
    for (let i = 0; i < rounds; i++) {
      for (const entry of renderers) {
        entry.r.set({ ...at(85 - 0.1 * (i + 1)) });
        await entry.r.ready;
        entry.r.render();
        entry.march.push(entry.r.stats.frameMs);
        entry.internalScale = entry.r.stats.internalScale;
        entry.r.set({ time: i + 1 });
        entry.r.render();
        entry.reshade.push(entry.r.stats.frameMs);
        entry.bytes = entry.r.stats.bytesHeld;
      }
    }
    const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
    return renderers.map((e) => ({ scale: e.internalScale, bytes: e.bytes, march: median(e.march), reshade: median(e.reshade) }));
  }, WIDTH, HEIGHT, SCALES, ROUNDS);
  console.log(`| internal scale | MiB held | marched ms/frame | × full | re-shaded ms/frame | × full |`);
  console.log('| ---: | ---: | ---: | ---: | ---: | ---: |');
  for (const row of rows) {
    console.log(`| ${row.scale.toFixed(2)} | ${(row.bytes / 2 ** 20).toFixed(1)} | ${row.march.toFixed(1)} | ${(row.march / rows[0].march).toFixed(2)} | ${row.reshade.toFixed(1)} | ${(row.reshade / rows[0].reshade).toFixed(2)} |`);
  }
} finally {
  await browser.close();
  server.close();
}
