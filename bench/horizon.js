// npm run bench:horizon: what the falling camera costs through the horizon. The full scene
// at 'default', 960×540, the camera looking down at the hole (and, at the fall's end, across it): at rest at r0 = 20 (the
// reference), falling at 20, 1.2, just inside the horizon, halfway in and at the fall's end
// (rain.js: the rain frame's set-up, the quadrature of the leg inside, a sky squeezed into a
// ring), one frame of each in turn, so that the machine's noise hits them alike: a frame after
// a camera move (every ray marched) and a re-shade (the camera at rest). Prints a Markdown
// table; writes bench/horizon-results.json.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { timeVariants } from './harness.js';
import { orbitPosition } from '../src/physics/orbit.js';

const ROUNDS = Number(process.env.BENCH_FRAMES ?? 7) * 2 + 1;
const SIZE = { width: 960, height: 540 };
const here = path.dirname(fileURLToPath(import.meta.url));
const at = (r, motion, target = [0, 0, 0]) => ({ time: 4, camera: { position: orbitPosition(r, 84, 30), target, fov: 120, ...(motion ? { motion } : {}) } });
const VARIANTS = {
  'at rest, r0 = 20': at(20),
  'falling, r0 = 20': at(20, 'fall'),
  'falling, r0 = 1.2': at(1.2, 'fall'),
  'falling, r0 = 0.99 (inside)': at(0.99, 'fall'),
  'falling, r0 = 0.5': at(0.5, 'fall'),
  'falling, r0 = 0.05 (the view all black cap)': at(0.05, 'fall'),
  'falling, r0 = 0.05, looking across the fall': at(0.05, 'fall', [3, 0, 0]),
};
const REFERENCE = 'at rest, r0 = 20';

const rows = await timeVariants(Object.fromEntries(Object.entries(VARIANTS).map(([name, options]) => [name, { module: '/dist/lib/black-hole.js', options }])), SIZE, ROUNDS);
const lines = [
  `Machine: ${os.cpus()[0]?.model ?? 'unknown CPU'} × ${os.cpus().length}, SwiftShader. ${SIZE.width}×${SIZE.height}, fov 120°, one frame of each in turn, median of ${ROUNDS}; × at rest: against the camera at rest at r0 = 20, same kind of frame, same rounds.`,
  '',
  '| camera | after a camera move (ms) | × at rest | camera at rest (ms) | × at rest |',
  '| --- | ---: | ---: | ---: | ---: |',
];
for (const name of Object.keys(VARIANTS)) {
  const [moved, still] = ['moved', 'still'].map((mode) => rows[`${name}/${mode}`]);
  const ratio = (row, mode) => (row.frameMs / rows[`${REFERENCE}/${mode}`].frameMs).toFixed(2);
  lines.push(`| ${name} | ${moved.frameMs.toFixed(1)} | ${ratio(moved, 'moved')} | ${still.frameMs.toFixed(1)} | ${ratio(still, 'still')} |`);
}
const table = lines.join('\n');
console.log(table);
fs.writeFileSync(path.join(here, 'horizon-results.json'), `${JSON.stringify({ date: new Date().toISOString(), rows, table }, null, 2)}\n`);
