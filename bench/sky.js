// npm run bench:sky: what the real sky costs. The full scene at 'default', 960×540, drawn
// by today's renderer (the catalogue's stars as points, each pixel's footprint, the sky
// pass) and by a build of the commit before it (bench/baseline.mjs: one ray a pixel, the
// procedural sky looked up in the geometry pass), one frame of each in turn, so that the
// machine's noise hits them alike: a frame after a camera move (every ray marched) and a
// re-shade (the camera at rest); and textures: 'filtered' against today's default. Prints a
// Markdown table; writes bench/sky-results.json.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { timeVariants } from './harness.js';
import { BASELINE, buildBaseline } from './baseline.mjs';
import { BENCH_SCENES } from './scenes.js';

const ROUNDS = Number(process.env.BENCH_FRAMES ?? 7) * 2 + 1;
const SIZE = { width: 960, height: 540 };
const here = path.dirname(fileURLToPath(import.meta.url));
const baseline = path.relative(path.join(here, '..'), buildBaseline());

const full = { ...BENCH_SCENES['full disk, r0 = 20'], quality: 'default' };
const starsOnly = { ...full, effects: { disk: false } };
const before = `full scene, ${BASELINE} (one ray a pixel, procedural sky)`;
const now = 'full scene, the real sky (points, footprints)';
// Each variant and the one its ratio is taken against (none: it is the 1).
const VARIANTS = {
  [before]: { module: `/${baseline}`, options: full },
  [now]: { module: '/dist/lib/black-hole.js', options: full, against: before },
  "full scene, textures: 'filtered' (the disk's texture over each pixel's footprint)": { module: '/dist/lib/black-hole.js', options: { ...full, textures: 'filtered' }, against: now },
  [`no disk, ${BASELINE}`]: { module: `/${baseline}`, options: starsOnly },
  'no disk, the real sky': { module: '/dist/lib/black-hole.js', options: starsOnly, against: `no disk, ${BASELINE}` },
};
const rows = await timeVariants(VARIANTS, SIZE, ROUNDS);
const lines = [
  `Machine: ${os.cpus()[0]?.model ?? 'unknown CPU'} × ${os.cpus().length}, SwiftShader. ${SIZE.width}×${SIZE.height}, one frame of each in turn, median of ${ROUNDS}; × against: the row named, in the same rounds.`,
  '',
  '| scene | frame | ms/frame | × against |',
  '| --- | --- | ---: | ---: |',
];
for (const mode of ['moved', 'still']) {
  const label = mode === 'moved' ? 'after a camera move (marched)' : 'camera at rest (re-shaded)';
  for (const [name, v] of Object.entries(VARIANTS)) {
    const row = rows[`${name}/${mode}`];
    const ratio = v.against ? `${(row.frameMs / rows[`${v.against}/${mode}`].frameMs).toFixed(2)} (${v.against === now ? 'against the real sky' : 'against before'})` : '1';
    lines.push(`| ${name} | ${label} | ${row.frameMs.toFixed(1)} | ${ratio} |`);
  }
}
const table = lines.join('\n');
console.log(table);
fs.writeFileSync(path.join(here, 'sky-results.json'), `${JSON.stringify({ date: new Date().toISOString(), rows, table }, null, 2)}\n`);
