// npm run bench: what accuracy costs in time. For each quality preset on the
// fixed scenes of bench/scenes.js: the median frame time in headless Chromium
// (SwiftShader, 640×360) with its ratio to 'seed' from the same run, and from
// the CPU twin on a pixel grid of the same scenes the errors of
// bench/accuracy.js and the steps per pixel; then what each effect switch
// saves on the full scene; a moving camera's cost; and what a frame costs each
// way the renderer can draw it (one pass or split, procedural or baked disk,
// antialiased, against the cost floor of any deferred shading). Prints
// Markdown tables and writes bench/results.json.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChrome } from '../tests/browser/chrome.js';
import { startServer } from '../tests/browser/server.js';
import { PRESET_NAMES } from '../src/physics/presets.js';
import { EFFECT_NAMES } from '../src/physics/scene.js';
import { measureAccuracy } from './accuracy.js';
import { measureKerrAccuracy } from './kerr.js';
import { BENCH_SCENES, BENCH_SIZE, FRAME_COST_SIZE, FRAME_COST_VARIANTS, KERR_PRESETS, KERR_SPINS, MOVING_VARIANTS } from './scenes.js';

const FRAMES = Number(process.env.BENCH_FRAMES ?? 7);
const GRID = { width: 64, height: 36 };
const here = path.dirname(fileURLToPath(import.meta.url));

const { server, url } = await startServer();
const { browser } = await launchChrome();
const page = await browser.newPage();
page.on('pageerror', (error) => console.error('page error:', error.message));
await page.goto(`${url}/tests/pages/bench.html`);
await page.waitForFunction('window.harnessReady === true');
const version = await browser.version();

const results = { machine: `${os.cpus()[0]?.model ?? 'unknown CPU'} × ${os.cpus().length}, ${version}, SwiftShader`, date: new Date().toISOString(), frames: FRAMES, size: BENCH_SIZE, grid: GRID, scenes: {} };
const started = Date.now();
for (const [scene, options] of Object.entries(BENCH_SCENES)) {
  results.scenes[scene] = {};
  // Interleave presets frame-set by frame-set so that machine noise hits them alike.
  for (const quality of PRESET_NAMES) {
    const timing = await page.evaluate((w, h, o, n) => window.timeScene(w, h, o, n), BENCH_SIZE.width, BENCH_SIZE.height, { ...options, quality }, FRAMES);
    const accuracy = measureAccuracy(options, quality, GRID);
    results.scenes[scene][quality] = { frameMs: timing.median, frameTimes: timing.times, compileMs: timing.compileMs, ...accuracy };
    process.stderr.write(`  ${scene} / ${quality}: ${timing.median.toFixed(1)} ms\n`);
  }
  const seed = results.scenes[scene].seed.frameMs;
  for (const quality of PRESET_NAMES) results.scenes[scene][quality].timeRatio = results.scenes[scene][quality].frameMs / seed;
}
// What each effect costs: the full scene at 'default' with one switch off at a
// time, as a ratio to the full program, each frame after a camera move (the
// whole frame's work), one frame of each variant per round so that the
// machine's noise hits them alike; and each variant's compile time.
const fullScene = { ...BENCH_SCENES['full disk, r0 = 20'], quality: 'default' };
// skyShift does nothing for a camera at rest (the same program): it is timed with the moving camera below.
const STATIC_EFFECTS = EFFECT_NAMES.filter((name) => name !== 'skyShift');
const effectVariants = { full: fullScene, ...Object.fromEntries(STATIC_EFFECTS.map((name) => [name, { ...fullScene, effects: { [name]: false } }])) };
results.effects = {};
for (const [name, options] of Object.entries(effectVariants)) {
  const made = await page.evaluate((n, w, h, o) => window.makeVariant(n, w, h, o), `effect ${name}`, BENCH_SIZE.width, BENCH_SIZE.height, options);
  results.effects[name] = { compileMs: made.compileMs, frameTimes: [] };
}
for (let round = 0; round < FRAMES; round++) {
  for (const name of Object.keys(effectVariants)) {
    results.effects[name].frameTimes.push((await page.evaluate((n) => window.timeVariant(n, 'moved'), `effect ${name}`)).ms);
  }
}
await page.evaluate(() => window.disposeVariants());
for (const m of Object.values(results.effects)) m.frameMs = [...m.frameTimes].sort((a, b) => a - b)[Math.floor(m.frameTimes.length / 2)];
for (const name of STATIC_EFFECTS) {
  results.effects[name].ratio = results.effects[name].frameMs / results.effects.full.frameMs;
  process.stderr.write(`  full scene without ${name}: ${results.effects[name].frameMs.toFixed(1)} ms\n`);
}
// What a moving camera costs: the full scene at 'default', the same camera at rest, orbiting and falling.
// Round-robin, one frame of each variant per round, so that the machine's noise hits them alike.
results.moving = {};
const movingTimes = Object.fromEntries(Object.keys(MOVING_VARIANTS).map((name) => [name, []]));
const variantOptions = (patch) => ({ ...fullScene, ...patch, camera: { ...fullScene.camera, ...patch.camera } });
for (let round = 0; round < 2 * FRAMES + 1; round++) {
  for (const [name, patch] of Object.entries(MOVING_VARIANTS)) {
    const one = await page.evaluate((w, h, o) => window.timeScene(w, h, o, 1), BENCH_SIZE.width, BENCH_SIZE.height, variantOptions(patch));
    movingTimes[name].push(one.median);
    if (round === 0) results.moving[name] = { compileMs: one.compileMs };
  }
}
for (const [name, times] of Object.entries(movingTimes)) {
  const sorted = [...times].sort((a, b) => a - b);
  results.moving[name].frameMs = sorted[Math.floor(sorted.length / 2)];
  results.moving[name].frameTimes = times;
  process.stderr.write(`  full scene, camera ${name}: ${results.moving[name].frameMs.toFixed(1)} ms\n`);
}
for (const m of Object.values(results.moving)) m.ratio = m.frameMs / results.moving['at rest'].frameMs;

// A spinning hole: the full scene at each plane preset with spins 0, 0.9 and
// 0.998, one frame of each in turn (median of 2·FRAMES + 1), its time against
// the same preset at spin 0 from the same rounds; and the Kerr march's errors
// against the reference (bench/kerr.js) on the CPU grid.
results.kerr = { frames: {}, accuracy: {} };
const kerrVariants = KERR_PRESETS.flatMap((quality) => KERR_SPINS.map((spin) => ({ quality, spin, name: `${quality}, spin ${spin}` })));
const kerrTimes = Object.fromEntries(kerrVariants.map((v) => [v.name, []]));
for (let round = 0; round < 2 * FRAMES + 1; round++) {
  for (const v of kerrVariants) {
    const one = await page.evaluate((w, h, o) => window.timeScene(w, h, o, 1), BENCH_SIZE.width, BENCH_SIZE.height, { ...fullScene, quality: v.quality, spin: v.spin });
    kerrTimes[v.name].push(one.median);
  }
}
for (const v of kerrVariants) {
  const sorted = [...kerrTimes[v.name]].sort((a, b) => a - b);
  results.kerr.frames[v.name] = { quality: v.quality, spin: v.spin, frameMs: sorted[Math.floor(sorted.length / 2)], frameTimes: kerrTimes[v.name] };
}
for (const v of kerrVariants) {
  const entry = results.kerr.frames[v.name];
  entry.ratio = entry.frameMs / results.kerr.frames[`${v.quality}, spin 0`].frameMs;
  process.stderr.write(`  full scene, ${v.name}: ${entry.frameMs.toFixed(1)} ms (× ${entry.ratio.toFixed(2)})\n`);
}
for (const spin of KERR_SPINS.filter((s) => s !== 0)) {
  results.kerr.accuracy[spin] = measureKerrAccuracy(BENCH_SCENES['full disk, r0 = 20'], spin, [...KERR_PRESETS, 'reference'], { width: 32, height: 18 });
}

// What a frame costs, drawn each way the renderer can, at 960×540: one frame
// of each variant per round, so that the machine's noise hits them alike. A
// page holds ~16 live WebGL contexts (Chromium loses the oldest past that), so
// the rows are timed in groups, each with the three rows the ratios are to
// (the frame before the split, the split frame at rest, the cost floor) made
// again in it: a row's ratios are to those of its own group's rounds.
results.frameCost = { size: FRAME_COST_SIZE, variants: {} };
const { width: cw, height: ch } = FRAME_COST_SIZE;
const names = Object.keys(FRAME_COST_VARIANTS);
const [before, floorName, stillName] = [names[0], 'cost floor (a pass reading the same targets)', 'split, camera at rest (shading only)'];
const references = [before, stillName, floorName];
const others = names.filter((name) => !references.includes(name));
const GROUP = 9;
const median = (times) => [...times].sort((a, b) => a - b)[Math.floor(times.length / 2)];
for (const name of names) results.frameCost.variants[name] = { mode: FRAME_COST_VARIANTS[name].mode ?? 'floor', frameTimes: [] };
for (let g = 0; g < others.length; g += GROUP) {
  const rows = [...references, ...others.slice(g, g + GROUP)];
  const times = Object.fromEntries(rows.map((name) => [name, []]));
  for (const name of rows) {
    const variant = FRAME_COST_VARIANTS[name];
    const made = variant.floor
      ? await page.evaluate((w, h) => window.makeFloor(w, h), cw, ch)
      : await page.evaluate((n, w, h, o) => window.makeVariant(n, w, h, o), name, cw, ch, { ...fullScene, ...variant.patch });
    Object.assign(results.frameCost.variants[name], made);
  }
  for (let round = 0; round < 2 * FRAMES + 1; round++) {
    for (const name of rows) {
      const variant = FRAME_COST_VARIANTS[name];
      const one = variant.floor ? await page.evaluate(() => window.timeFloor()) : await page.evaluate((n, m) => window.timeVariant(n, m), name, variant.mode);
      times[name].push(one.ms);
      if (one.geometryPasses !== undefined) Object.assign(results.frameCost.variants[name], { geometryPasses: one.geometryPasses, shadingPasses: one.shadingPasses, frameKind: one.frameKind });
    }
  }
  await page.evaluate(() => window.disposeVariants());
  const [beforeMs, stillMs, floorMs] = references.map((name) => median(times[name]));
  for (const name of rows) {
    const entry = results.frameCost.variants[name];
    entry.frameTimes.push(...times[name]);
    if (references.includes(name)) continue;
    entry.frameMs = median(times[name]);
    Object.assign(entry, { ratio: entry.frameMs / beforeMs, stillRatio: entry.frameMs / stillMs, floorRatio: entry.frameMs / floorMs });
  }
}
// The reference rows over every group's rounds, and their ratios to each other from them.
const pooled = Object.fromEntries(references.map((name) => [name, median(results.frameCost.variants[name].frameTimes)]));
for (const name of references) {
  const entry = results.frameCost.variants[name];
  Object.assign(entry, { frameMs: pooled[name], ratio: pooled[name] / pooled[before], stillRatio: pooled[name] / pooled[stillName], floorRatio: pooled[name] / pooled[floorName] });
}
for (const [name, entry] of Object.entries(results.frameCost.variants)) process.stderr.write(`  frame cost, ${name}: ${entry.frameMs.toFixed(1)} ms\n`);
results.seconds = (Date.now() - started) / 1000;
await browser.close();
server.close();

const e = (x) => (x === 0 ? '0' : x.toExponential(1));
const lines = [
  `Machine: ${results.machine}. Frame: ${BENCH_SIZE.width}×${BENCH_SIZE.height}, median of ${FRAMES}. Errors: CPU twin on a ${GRID.width}×${GRID.height} grid, rays with |b/bc − 1| ≥ 1e-3.`,
  '',
  '| scene | preset | ms/frame | × seed | steps mean / max | sky error on screen, max (rad) | shadow edge (rel.) | 1st crossing r (rel., max) | 2nd crossing r (rel., max) |',
  '| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |',
];
for (const [scene, byPreset] of Object.entries(results.scenes)) {
  for (const [quality, m] of Object.entries(byPreset)) {
    lines.push(`| ${scene} | ${quality} | ${m.frameMs.toFixed(1)} | ${m.timeRatio.toFixed(2)} | ${m.steps.mean.toFixed(0)} / ${m.steps.max} | ${e(m.sky.max)} | ${e(m.shadowEdge)} | ${e(m.crossing0.max)} | ${e(m.crossing1.max)} |`);
  }
}
lines.push(
  '',
  `Effects on the full scene at 'default' (full program: ${results.effects.full.frameMs.toFixed(1)} ms/frame, compiled in ${results.effects.full.compileMs.toFixed(0)} ms):`,
  '',
  '| switched off | ms/frame | × full | compile ms |',
  '| --- | ---: | ---: | ---: |',
  ...STATIC_EFFECTS.map((name) => {
    const m = results.effects[name];
    return `| ${name} | ${m.frameMs.toFixed(1)} | ${m.ratio.toFixed(2)} | ${m.compileMs.toFixed(0)} |`;
  }),
);
lines.push(
  '',
  `A moving camera on the full scene at 'default' (the aberration of every pixel, the camera's factor in g, the sky's shift; one frame of each in turn, median of ${2 * FRAMES + 1}):`,
  '',
  '| camera | ms/frame | × at rest | compile ms |',
  '| --- | ---: | ---: | ---: |',
  ...Object.entries(results.moving).map(([name, m]) => `| ${name} | ${m.frameMs.toFixed(1)} | ${m.ratio.toFixed(2)} | ${m.compileMs.toFixed(0)} |`),
);
lines.push(
  '',
  `What a frame costs, the full scene at 'default', ${cw}×${ch} (one frame of each in turn, median of ${2 * FRAMES + 1}, in groups of up to ${GROUP + references.length} live contexts, each group with the rows the ratios are to; ratios to the single pass with the procedural textures, the frame before the split, and to the split frame at rest, in the same group's rounds):`,
  '',
  '| frame | ms/frame | × before | × at rest | × floor | passes per frame (geometry / shading) | made by (stats.frameKind) |',
  '| --- | ---: | ---: | ---: | ---: | --- | --- |',
  ...Object.entries(results.frameCost.variants).map(([name, m]) => {
    const rounds = 2 * FRAMES + 2; // the counters are the last group's renderer's: its rounds and its first, untimed frame
    const passes = m.geometryPasses === undefined ? '' : `${(m.geometryPasses / rounds).toFixed(2)} / ${(m.shadingPasses / rounds).toFixed(2)}`;
    return `| ${name} | ${m.frameMs.toFixed(1)} | ${m.ratio.toFixed(3)} | ${m.stillRatio.toFixed(2)} | ${m.floorRatio.toFixed(1)} | ${passes} | ${m.frameKind ?? ''} |`;
  }),
);
lines.push(
  '',
  `A spinning hole, the full scene (one frame of each in turn, median of ${2 * FRAMES + 1}; × spin 0: against the same preset at spin 0 in the same rounds). Errors: the Kerr march on a 32×18 grid against the double-precision reference, median / 99th percentile:`,
  '',
  '| preset | spin | ms/frame | × spin 0 | steps mean / max | sky error (rad) | 1st crossing r (rel.) |',
  '| --- | ---: | ---: | ---: | ---: | ---: | ---: |',
  ...[...KERR_PRESETS, 'reference'].flatMap((quality) => KERR_SPINS.filter((s) => s !== 0).map((spin) => {
    const frame = results.kerr.frames[`${quality}, spin ${spin}`];
    const a = results.kerr.accuracy[spin][quality];
    const time = frame ? `${frame.frameMs.toFixed(1)} | ${frame.ratio.toFixed(2)}` : '– | –';
    return `| ${quality} | ${spin} | ${time} | ${a.steps.mean.toFixed(0)} / ${a.steps.max} | ${e(a.sky.median)} / ${e(a.sky.p99)} | ${e(a.crossing.median)} / ${e(a.crossing.p99)} |`;
  })),
);
const table = lines.join('\n');
console.log(table);
fs.writeFileSync(path.join(here, 'results.json'), `${JSON.stringify({ ...results, table }, null, 2)}\n`);
console.log(`\nwrote bench/results.json in ${results.seconds.toFixed(0)} s`);
