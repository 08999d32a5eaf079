// What a user does: pack the package (its prepack builds the library from the
// sources, in a copy of the repository with no dist/), install the tarball
// into an empty project, build a page that imports it by name with Vite, open
// that page in Chromium and render; import '<name>/physics' in plain Node; and
// type-check a TypeScript file against the installed declarations.

import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { build } from 'vite';
import { B_CRIT } from '../../src/physics/constants.js';
import { deflectionFromInfinity } from '../../src/physics/exact.js';
import { connect, trackProblems } from './harness.js';
import { ROOT, startServer } from './server.js';

const pkg = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';
// What the source copy needs to build the library; nothing built, no tests.
const SOURCES = ['package.json', 'package-lock.json', 'vite.config.js', 'src', 'shaders', 'scripts', 'types', 'README.md', 'LICENSE', 'CHANGELOG.md', 'custom-elements.json'];

const run = (command, args, cwd) => execFileSync(command, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, npm_config_update_notifier: 'false' } });

const PAGE = `<!doctype html>
<html lang="en">
  <head><meta charset="utf-8" /><link rel="icon" href="data:," /><title>consumer</title>
    <style>black-hole-view { width: 320px; height: 180px; } body { min-height: 3000px; }</style></head>
  <body>
    <black-hole-view id="view" quality="draft" time="3" pixel-ratio="1"></black-hole-view>
    <black-hole-view id="spinning" quality="draft" time="3" pixel-ratio="1" spin="0.9"></black-hole-view>
    <canvas id="canvas" width="160" height="90" style="width: 160px; height: 90px"></canvas>
    <script type="module" src="./main.js"></script>
  </body>
</html>
`;
const MAIN = `import { createBlackHole, PRESET_NAMES } from '${pkg.name}';
import { shaderSources } from '${pkg.name}/shaders';

const summary = ({ width, height, data }) => {
  let lit = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i] + data[i + 1] + data[i + 2] > 60) lit++;
  const at = (x, y) => { const i = (y * width + x) * 4; return data[i] + data[i + 1] + data[i + 2]; };
  // Just above the middle: inside the shadow, clear of the disk's near side, which crosses the middle.
  return { width, height, litFraction: lit / (width * height), shadow: at(width >> 1, Math.round(height * 0.44)) };
};
window.run = async () => {
  const hole = createBlackHole(document.getElementById('canvas'), { quality: 'draft', time: 3 });
  await hole.ready;
  hole.render();
  const direct = summary(hole.readPixels());
  const drawn = async (view) => {
    if (view.state !== 'ready') await new Promise((resolve) => view.addEventListener('load', resolve, { once: true }));
    // The element draws in animation frames, a costly frame in several slices: wait until one is shown.
    await new Promise((resolve) => { const shown = () => (view.renderer.stats.frames > 0 ? resolve() : requestAnimationFrame(shown)); shown(); });
    // A frame drawn before the catalogue came in says 'loading'; the frame the element draws once it is ready says what it drew.
    await new Promise((resolve) => { const settled = () => (view.renderer.stats.sky !== 'loading' ? resolve() : requestAnimationFrame(settled)); settled(); });
    const { cameraModel, sky, stars } = view.renderer.stats;
    return { ...summary(view.renderer.readPixels()), state: view.state, distance: view.distance, cameraModel, sky, stars };
  };
  const element = await drawn(document.getElementById('view'));
  const spinning = await drawn(document.getElementById('spinning'));
  return { direct, element, spinning, presets: PRESET_NAMES, fragmentLines: shaderSources({ quality: 'draft' }).fragment.split('\\n').length };
};
window.harnessReady = true;
`;
const NODE_SCRIPT = `import { B_CRIT, shadowAngularRadius, traceRay, deflectionFromInfinity, kerrCamera, marchKerr, resolveQuality } from '${pkg.name}/physics';
const trace = traceRay([0, 0, 20], [0, 0, -1], { quality: 'reference' });
const kerr = marchKerr(kerrCamera(0.9, [0, 1, 20]), [0, 0, -1], resolveQuality('default'));
const far = traceRay([0, 0, 1e4], [Math.sin(1e-3), 0, -Math.cos(1e-3)], { quality: 'reference' });
console.log(JSON.stringify({ bc: B_CRIT, psi: shadowAngularRadius(20), fate: trace.fate, farFate: far.fate, kerrFate: kerr.fate, alpha: deflectionFromInfinity(100), hasDocument: typeof document !== 'undefined' }));
`;

describe(`the packed package, installed as ${pkg.name}`, () => {
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'bh-consumer-'));
  const source = path.join(work, 'source');
  const app = path.join(work, 'app');
  let tarball;
  let files;

  beforeAll(() => {
    fs.mkdirSync(source);
    for (const entry of SOURCES) fs.cpSync(path.join(ROOT, entry), path.join(source, entry), { recursive: true });
    fs.symlinkSync(path.join(ROOT, 'node_modules'), path.join(source, 'node_modules'), 'dir');
    // --foreground-scripts shows prepack's output in errors; the tarball's name is the last line.
    const packed = run(NPM, ['pack', '--foreground-scripts', '--pack-destination', work], source).trim().split('\n').at(-1);
    tarball = path.join(work, packed);
    files = run('tar', ['-tzf', tarball], work).split('\n').filter(Boolean).map((f) => f.replace(/^package\//, ''));
    fs.mkdirSync(app);
    fs.writeFileSync(path.join(app, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }, null, 2));
    run(NPM, ['install', tarball, '--no-audit', '--no-fund', '--offline'], app);
  });
  afterAll(() => fs.rmSync(work, { recursive: true, force: true }));

  it('packs the built library, its types and manifest, and nothing a user does not need', () => {
    for (const file of ['package.json', 'README.md', 'LICENSE', 'CHANGELOG.md', 'custom-elements.json', 'dist/lib/black-hole.js', 'dist/lib/physics.js', 'dist/lib/shaders.js', 'dist/lib/sky.bin', 'types/index.d.ts', 'types/physics.d.ts', 'types/shaders.d.ts']) {
      expect(files).toContain(file);
    }
    expect(files.filter((f) => /^(tests|src|figures|bench|scripts)\/|\.png$|fixtures|goldens/.test(f))).toEqual([]);
    const installed = JSON.parse(fs.readFileSync(path.join(app, 'node_modules', pkg.name, 'package.json'), 'utf8'));
    expect(installed.dependencies ?? {}).toEqual({});
    expect(installed.version).toBe(pkg.version);
  });

  it('imports by name from a page built with Vite and renders: shadow in the middle, disk lit, the element ready; a wheel and a finger over a view scroll the page', async () => {
    fs.writeFileSync(path.join(app, 'index.html'), PAGE);
    fs.writeFileSync(path.join(app, 'main.js'), MAIN);
    await build({ root: app, configFile: false, logLevel: 'warn', build: { outDir: 'dist', emptyOutDir: true } });
    const { server, url } = await startServer(path.join(app, 'dist'));
    const browser = await connect();
    const page = await browser.newPage();
    const problems = trackProblems(page);
    try {
      await page.goto(`${url}/index.html`);
      await page.waitForFunction('window.harnessReady === true');
      const result = await page.evaluate(() => window.run());
      for (const image of [result.direct, result.element, result.spinning]) {
        expect(image.shadow).toBeLessThan(20);
        expect(image.litFraction).toBeGreaterThan(0.03);
      }
      expect(result.direct).toMatchObject({ width: 160, height: 90 });
      expect(result.element).toMatchObject({ width: 320, height: 180, state: 'ready', distance: 20 });
      expect(result.spinning).toMatchObject({ width: 320, height: 180, state: 'ready', cameraModel: 'zamo' }); // the Kerr march ships too
      // The catalogue came with the package: the user's Vite copied sky.bin, found by new URL(…, import.meta.url).
      expect(result.element).toMatchObject({ sky: 'catalog', stars: 41411 });
      // A plain wheel over a view scrolls the page (the element's cooperative gestures).
      await page.mouse.move(160, 90);
      await page.mouse.wheel({ deltaY: 400 });
      await page.waitForFunction(() => window.scrollY > 0);
      // And a finger's vertical swipe over a view (real touch events; the page reloads as a touch screen).
      await page.setViewport({ width: 800, height: 600, isMobile: true, hasTouch: true });
      await page.waitForFunction('window.harnessReady === true');
      await page.evaluate(() => window.scrollTo(0, 0));
      const azimuth = await page.evaluate(() => document.getElementById('view').azimuth);
      const finger = await page.touchscreen.touchStart(160, 120);
      for (let k = 1; k <= 10; k++) await finger.move(160, 120 - 10 * k);
      await finger.end();
      await page.waitForFunction(() => window.scrollY > 40);
      expect(await page.evaluate(() => document.getElementById('view').azimuth)).toBe(azimuth); // it scrolled, and did not orbit
      expect(result.presets).toEqual(['seed', 'draft', 'default', 'high', 'reference']);
      expect(result.fragmentLines).toBeGreaterThan(200);
      expect(problems).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
      server.close();
    }
  });

  it(`imports ${pkg.name}/physics in plain Node, with no DOM`, () => {
    fs.writeFileSync(path.join(app, 'physics.mjs'), NODE_SCRIPT);
    const out = JSON.parse(run(process.execPath, ['physics.mjs'], app));
    expect(out.hasDocument).toBe(false);
    expect(out.bc).toBe(B_CRIT);
    expect(out.psi).toBeCloseTo(Math.asin((B_CRIT * Math.sqrt(1 - 1 / 20)) / 20), 14);
    expect(out.fate).toBe('horizon');
    expect(out.farFate).toBe('escaped'); // b ≈ 10 ≫ bc
    expect(out.kerrFate).toBe('horizon'); // straight at a spinning hole
    expect(out.alpha).toBe(deflectionFromInfinity(100)); // the same exact reference as the sources'
  });

  it('type-checks a TypeScript consumer against the installed declarations', () => {
    for (const file of ['consumer.ts', 'node-consumer.ts']) fs.copyFileSync(path.join(ROOT, 'tests/types', file), path.join(app, file));
    const config = JSON.parse(fs.readFileSync(path.join(ROOT, 'tests/types/tsconfig.json'), 'utf8').replace(/^\s*\/\/.*$/gm, ''));
    fs.writeFileSync(path.join(app, 'tsconfig.json'), JSON.stringify(config));
    const tsc = path.join(ROOT, 'node_modules/typescript/bin/tsc');
    expect(() => run(process.execPath, [tsc, '-p', app], app)).not.toThrow();
  });
});
