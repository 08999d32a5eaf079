// The package and the article in one engine, the set each of
// engine-chromium/-firefox/-webkit.test.js runs (a file each, so that they run
// side by side): five scenes drawn by createBlackHole from the built package,
// held against the CPU twin's fates (the shadow dark, the disk bright, no
// magenta pixel of a broken ray); the article loading with no error and every
// view drawing; and the element answering a drag. tests/browser/engines.js
// says how each engine is driven; one that is not installed is skipped, and
// says how to install it.

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { orbitPosition } from '../../src/physics/camera.js';
import { ENGINES, engineRunner } from './engines.js';
import { expectedFateImage } from './fate.js';

const WIDTH = 96;
const HEIGHT = 54;
const SCENES = {
  default: { time: 4, camera: { position: orbitPosition(20, 80), fov: 45 } },
  draft: { time: 4, quality: 'draft', camera: { position: orbitPosition(20, 80), fov: 45 } },
  seed: { time: 4, quality: 'seed', camera: { position: orbitPosition(20, 80), fov: 45 } },
  'spin 0.9': { time: 4, spin: 0.9, camera: { position: orbitPosition(15, 80), fov: 55 } },
  'falling camera': { time: 4, camera: { position: orbitPosition(8, 80, 20), motion: 'fall', fov: 80 } },
};
/** The darkest a shadow pixel may be drawn (its largest channel, of 255); the disk's median at least. */
const SHADOW_MAX = 8;
const DISK_MEDIAN_MIN = 40;

/** Pixels whose fate, and every neighbour's, is the horizon with no disk in front: the shadow's inside. */
function shadowInside(traces) {
  const dark = (x, y) => x >= 0 && y >= 0 && x < WIDTH && y < HEIGHT && traces[y * WIDTH + x].fate === 'horizon' && !traces[y * WIDTH + x].crossedDisk;
  const inside = [];
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      if ([-1, 0, 1].every((dy) => [-1, 0, 1].every((dx) => dark(x + dx, y + dy)))) inside.push(y * WIDTH + x);
    }
  }
  return inside;
}

/** The CPU twin's shadow and disk pixels of each scene. */
const expectedScenes = () => Object.fromEntries(Object.entries(SCENES).map(([name, options]) => {
  const { traces } = expectedFateImage({ ...options, output: 'fate' }, WIDTH, HEIGHT);
  return [name, { shadow: shadowInside(traces), disk: traces.flatMap((t, i) => (t.crossedDisk ? [i] : [])) }];
}));

/** Registers the set for `engine` ('chromium', 'firefox' or 'webkit'), or one skipped test that says why. */
export function engineSuite(engine) {
  const skip = ENGINES[engine].missing();
  if (skip) {
    console.warn(`engines test: ${engine} skipped: ${skip}`);
    describe(`in ${engine}`, () => it.skip(`skipped: ${skip}`, () => {}));
    return;
  }

  describe(`in ${engine}`, () => {
    let expected = null;
    const runner = engineRunner();
    let driver = null;
    beforeAll(async () => {
      expected = expectedScenes();
      driver = await runner.use(engine);
    });
    afterAll(() => runner.stop());

    it('draws five scenes from the package: the shadow dark, the disk bright, no broken ray', async () => {
      await driver.open('/tests/pages/engines.html');
      await driver.run(() => new Promise((resolve) => {
        const check = () => (window.harnessReady ? resolve() : setTimeout(check, 20));
        check();
      }));
      for (const [name, options] of Object.entries(SCENES)) {
        const drawn = await driver.run((w, h, o) => window.drawScene(w, h, o), WIDTH, HEIGHT, options);
        const brightest = (i) => Math.max(drawn.pixels[4 * i], drawn.pixels[4 * i + 1], drawn.pixels[4 * i + 2]);
        const { shadow, disk } = expected[name];
        expect(shadow.length, name).toBeGreaterThan(20);
        expect(disk.length, name).toBeGreaterThan(50);
        const lit = shadow.filter((i) => brightest(i) > SHADOW_MAX);
        expect(lit.length / shadow.length, `${name} in ${driver.version}: shadow pixels drawn lit`).toBeLessThanOrEqual(0.01);
        const diskLevels = disk.map(brightest).sort((a, b) => a - b);
        expect(diskLevels[Math.floor(diskLevels.length / 2)], `${name}: the disk's median`).toBeGreaterThanOrEqual(DISK_MEDIAN_MIN);
        let magenta = 0;
        for (let i = 0; i < drawn.pixels.length; i += 4) if (drawn.pixels[i] === 255 && drawn.pixels[i + 1] === 0 && drawn.pixels[i + 2] === 255) magenta++;
        expect(magenta, `${name}: pixels of a broken ray`).toBe(0);
      }
      expect([...driver.errors(), ...await driver.run(() => window.pageErrors)]).toEqual([]);
    });

    it('loads the article with no error, and every view draws', async () => {
      // Bounded at 360 s, a bound for a hang: in Chromium the article shares one GPU process with the other files of
      // the suite, and one fresh run, beside the 24-view gallery, passed 240 s (alone it takes 20-35 s).
      await driver.open('/dist/index.html');
      // Waits poll on a timer: a page busy compiling may hold its animation frames back.
      const count = await driver.run(() => new Promise((resolve) => {
        const check = () => (customElements.get('black-hole-view') ? resolve(document.querySelectorAll('black-hole-view').length) : setTimeout(check, 50));
        check();
      }));
      expect(count).toBeGreaterThanOrEqual(6);
      for (let index = 0; index < count; index++) {
        // One view at a time: each compiles its programs as it comes into view (seconds on a software GL).
        const view = await driver.run((i) => new Promise((resolve) => {
          const element = document.querySelectorAll('black-hole-view')[i];
          element.scrollIntoView({ block: 'center' });
          const started = performance.now();
          const check = () => {
            const drawn = element.state === 'error' || (element.state === 'ready' && element.renderer?.stats.frames > 0);
            // Bounded below the drivers' own script limit (110 s), so that a view that never draws is named
            // (a view waits its turn on the GPU behind the other test files of the same browser).
            if (drawn || performance.now() - started > 100000) {
              // What the view's canvas shows is the frame it drew (the page's context hands each view its picture):
              // the share of pixels within 2/255 of readPixels(), read in one task, so no frame comes between.
              let shown = null;
              if (element.state === 'ready' && drawn) {
                const frame = element.renderer.readPixels();
                const copy = Object.assign(document.createElement('canvas'), { width: frame.width, height: frame.height }).getContext('2d');
                copy.drawImage(element.canvas, 0, 0);
                const seen = copy.getImageData(0, 0, frame.width, frame.height).data;
                let same = 0;
                for (let p = 0; p < seen.length; p += 4) if ([0, 1, 2].every((c) => Math.abs(seen[p + c] - frame.data[p + c]) <= 2)) same++;
                shown = same / (frame.width * frame.height);
              }
              resolve({ id: element.id || element.getAttribute('alt').slice(0, 12), shown, state: drawn ? element.state : `${element.state}, ${element.renderer?.stats.frames} frames, visible: ${element.visible}` });
            } else setTimeout(check, 50);
          };
          check();
        }), index);
        expect(view.state, view.id).toBe('ready');
        expect(view.shown, view.id).toBeGreaterThan(0.99);
      }
      expect([...driver.errors(), ...await driver.run(() => window.pageErrors ?? [])]).toEqual([]);
    }, 360000);

    it('answers a drag on a view: the camera orbits', async () => {
      await driver.open('/tests/pages/element.html');
      const before = await driver.run(async () => {
        const view = document.getElementById('one');
        await new Promise((resolve) => {
          const check = () => (view.state === 'ready' && view.renderer?.stats.frames > 0 ? resolve() : requestAnimationFrame(check));
          check();
        });
        view.scrollIntoView({ block: 'center' });
        return view.azimuth;
      });
      await driver.drag('#one', 120);
      const after = await driver.run(() => document.getElementById('one').azimuth);
      expect(Math.abs(after - before), 'degrees turned by a 120 px drag').toBeGreaterThan(5);
    });
  });
}
