// The real sky, lensed as it is: a star is a point of the right brightness
// wherever the lens puts it (against the exact lens map of src/physics/exact.js),
// and the catalogue's stars are where the sky has them (against d3-celestial's
// own numbers, read here, not through the renderer's bake).

import fs from 'node:fs';
import { createRequire } from 'node:module';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { connect, usePage, renderInPage } from './harness.js';
import { luminance, spot } from './starSpots.js';
import { exactMagnification } from '../../src/physics/footprint.js';
import { imageAngle as lensImageAngle } from '../../src/physics/lensMap.js';
import { coordinateToLocal } from '../../src/physics/camera.js';
import { equatorialDirection, orientationMatrix, applyMatrix } from '../../src/physics/skyFrame.js';
import { cross, dot, normalize } from '../../src/physics/vec3.js';

const require = createRequire(import.meta.url);
const STARS_ONLY = { time: 0, effects: { disk: false, galaxy: false, tonemap: false } };

describe('a star behind the hole', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));
  // From r0 = 20 the Einstein ring of a star at infinity is 20.2° off the hole (the shadow's edge 7.3°).
  const R0 = 20;
  const SIZE = 480;
  const FOV = 60;
  const pixelAngle = (2 * Math.tan((FOV * Math.PI) / 360)) / SIZE;
  const camera = { position: [0, 0, R0], target: [0, 0, 0], up: [0, 1, 0], fov: FOV };
  const imageAngle = (phi) => lensImageAngle(R0, phi); // the exact lens map, bisected (src/physics/lensMap.js)
  const onScreen = (alpha, side) => SIZE / 2 + (side * Math.tan(alpha)) / pixelAngle;

  it('shows two point images where the exact lens map puts them, their light in the exact ratio', async () => {
    const beta = (4 * Math.PI) / 180;
    const star = { direction: [Math.sin(beta), 0, -Math.cos(beta)], magnitude: 4, temperature: 6500 };
    const image = await renderInPage(context.page, SIZE, SIZE, { ...STARS_ONLY, exposure: 0.3, camera, sky: { stars: [star] } });
    const lum = luminance(image);
    const primary = { alpha: imageAngle(Math.PI - beta), side: 1 };
    const secondary = { alpha: imageAngle(Math.PI + beta), side: -1 };
    const found = [primary, secondary].map((img) => ({ ...img, mu: exactMagnification(R0, img.alpha).mu, spot: spot(lum, SIZE, onScreen(img.alpha, img.side), SIZE / 2, 6) }));
    for (const { alpha, side, spot: s } of found) {
      expect(Math.abs(s.x - onScreen(alpha, side))).toBeLessThanOrEqual(1);
      expect(Math.abs(s.y - SIZE / 2)).toBeLessThanOrEqual(1);
      expect(s.near).toBeGreaterThanOrEqual(0.8); // a point, not an arc
    }
    const [p, q] = found;
    expect(Math.abs(p.spot.total / q.spot.total / (p.mu / q.mu) - 1)).toBeLessThanOrEqual(0.05);
    // And the primary's light is the star's flux × μ (flux 1 at magnitude 4, × exposure).
    expect(Math.abs(p.spot.total / (0.3 * p.mu) - 1)).toBeLessThanOrEqual(0.05);
  });

  it('exactly behind, becomes the Einstein ring at its exact radius', async () => {
    const star = { direction: [0, 0, -1], magnitude: 4, temperature: 6500 };
    const image = await renderInPage(context.page, SIZE, SIZE, { ...STARS_ONLY, exposure: 0.3, camera, sky: { stars: [star] } });
    const lum = luminance(image);
    const ring = Math.tan(imageAngle(Math.PI)) / pixelAngle;
    let weight = 0;
    let sum = 0;
    for (let y = 0; y < SIZE; y++) {
      for (let x = 0; x < SIZE; x++) {
        const r = Math.hypot(x + 0.5 - SIZE / 2, y + 0.5 - SIZE / 2);
        if (Math.abs(r - ring) > 6) continue;
        weight += lum[y * SIZE + x];
        sum += lum[y * SIZE + x] * r;
      }
    }
    expect(weight).toBeGreaterThan(0);
    expect(Math.abs(sum / weight - ring)).toBeLessThanOrEqual(1);
  });
});

describe('the catalogue, unlensed', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));
  const catalogue = JSON.parse(fs.readFileSync(require.resolve('d3-celestial/data/stars.8.json'), 'utf8'));
  const named = (id) => {
    const f = catalogue.features.find((s) => s.id === id);
    return { magnitude: f.properties.mag, direction: applyMatrix(orientationMatrix('equatorial'), equatorialDirection((f.geometry.coordinates[0] * Math.PI) / 180, (f.geometry.coordinates[1] * Math.PI) / 180)) };
  };
  // Hipparcos numbers of Betelgeuse, Rigel, Bellatrix and Polaris.
  const BETELGEUSE = named(27989);
  const RIGEL = named(24436);
  const BELLATRIX = named(25336);
  const POLARIS = named(11767);
  const [W, H, FOV] = [640, 480, 40];

  /** A camera 1e4 rs from the hole, 90° off the view, looking along `view`: where each star should fall, and the frame. */
  async function look(view, up) {
    const side = normalize(cross(view, up));
    const position = side.map((x) => 1e4 * x);
    const camera = { position, target: position.map((x, i) => x + view[i]), up, fov: FOV };
    const image = await renderInPage(context.page, W, H, { ...STARS_ONLY, exposure: 0.02, effects: { ...STARS_ONLY.effects, lensing: false }, camera, sky: { orientation: 'equatorial' } });
    const forward = normalize(view);
    const right = normalize(cross(forward, up));
    const trueUp = cross(right, forward);
    const tanHalf = Math.tan((FOV * Math.PI) / 360);
    const project = (d) => {
      const n = coordinateToLocal(position, d);
      const f = dot(n, forward);
      return { x: ((dot(n, right) / f / (tanHalf * (W / H)) + 1) * W) / 2, y: ((1 - dot(n, trueUp) / f / tanHalf) * H) / 2 };
    };
    return { lum: luminance(image), project };
  }

  it('puts Betelgeuse, Rigel and Bellatrix where the sky has them, brightest first', async () => {
    const centre = normalize([0, 1, 2].map((i) => BETELGEUSE.direction[i] + RIGEL.direction[i]));
    const { lum, project } = await look(centre, [0, 1, 0]);
    const found = [RIGEL, BETELGEUSE, BELLATRIX].map((star) => {
      const at = project(star.direction);
      return { at, spot: spot(lum, W, at.x, at.y, 4) };
    });
    for (const { at, spot: s } of found) {
      expect(Math.hypot(s.x - at.x, s.y - at.y)).toBeLessThanOrEqual(1);
    }
    expect(found[0].spot.total).toBeGreaterThan(found[1].spot.total); // Rigel 0.18 brighter than Betelgeuse 0.45
    expect(found[1].spot.total).toBeGreaterThan(found[2].spot.total); // than Bellatrix 1.64
    // North up: Betelgeuse (east of Rigel) is on the left, as on the sky.
    expect(found[1].at.x).toBeLessThan(found[0].at.x);
  });

  it('puts Polaris by the north celestial pole, on +y', async () => {
    const { lum, project } = await look([0, 1, 0], [0, 0, -1]);
    const at = project(POLARIS.direction);
    const s = spot(lum, W, at.x, at.y, 4);
    expect(s.total).toBeGreaterThan(0.02 * 0.5);
    expect(Math.hypot(s.x - at.x, s.y - at.y)).toBeLessThanOrEqual(1);
  });
});

describe('the stars in both paths', () => {
  const context = usePage();
  afterAll(() => expect(context.errors).toEqual([]));

  it('the split frame and the single pass draw each star at the same place and as bright (their footprints measured two ways)', async () => {
    const [W, H] = [192, 108];
    const scene = { ...STARS_ONLY, exposure: 0.3, camera: { position: [0, 2, 20], target: [0, 0, 0], fov: 45 } };
    const split = await renderInPage(context.page, W, H, scene);
    const single = await renderInPage(context.page, W, H, { ...scene, passes: 'single' });
    expect(split.stats.path).toBe('split');
    expect(single.stats.path).toBe('single');
    const a = luminance(split);
    const b = luminance(single);
    // Outside 3.5 shadow radii (7.3° from r0 = 20; the Einstein ring is at 2.8), where the lens changes
    // slowly across a quad. Nearer, where the tangential magnification changes fastest, one pass's
    // first-order footprint puts a star's light off by up to a factor of 2 (measured, 120 stars
    // outside 2 radii: median 1.6%, one in ten beyond 24%): the split frame is the one to trust there.
    const shadow = Math.tan((7.3 * Math.PI) / 180) / ((2 * Math.tan((22.5 * Math.PI) / 180)) / H);
    const ratios = [];
    const shifts = [];
    for (let y = 3; y < H - 3; y++) {
      for (let x = 3; x < W - 3; x++) {
        const v = a[y * W + x];
        if (Math.hypot(x + 0.5 - W / 2, y + 0.5 - H / 2) < 3.5 * shadow) continue;
        if (v < 0.05 || v > 0.9 || [-1, 0, 1].some((dy) => [-1, 0, 1].some((dx) => a[(y + dy) * W + x + dx] > v))) continue;
        const p = spot(a, W, x + 0.5, y + 0.5, 2.5);
        const q = spot(b, W, x + 0.5, y + 0.5, 2.5);
        shifts.push(Math.hypot(p.x - q.x, p.y - q.y));
        ratios.push(Math.abs(q.total / p.total - 1));
      }
    }
    // One pass's footprint is a one-sided difference across its quad (first order), the split's central
    // (second order). Measured over 48 stars: light, median 0.6%, nine in ten within 1.6%, the worst
    // 2.6%; centroids, median 0.006 px, nine in ten within 0.014 px, the worst 0.028 px.
    ratios.sort((u, w) => u - w);
    shifts.sort((u, w) => u - w);
    expect(ratios.length).toBeGreaterThan(10);
    expect(ratios[Math.floor(ratios.length / 2)]).toBeLessThan(0.012);
    expect(ratios[Math.floor(0.9 * ratios.length)]).toBeLessThan(0.03);
    expect(ratios.at(-1)).toBeLessThan(0.05);
    expect(shifts[Math.floor(shifts.length / 2)]).toBeLessThan(0.012);
    expect(shifts[Math.floor(0.9 * shifts.length)]).toBeLessThan(0.03);
    expect(shifts.at(-1)).toBeLessThan(0.05);
  });
});

describe('the catalogue, loading', () => {
  /**
   * A fresh page of the render harness (the catalogue is fetched once per page) whose request for
   * the catalogue goes to `onCatalogue(request)`; `body(page)` runs on it, and the page's errors
   * must stay none.
   */
  async function withCatalogueRequest(onCatalogue, body) {
    const browser = await connect();
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.setRequestInterception(true);
    page.on('request', (request) => (request.url().endsWith('/sky.bin') ? onCatalogue(request) : request.continue()));
    try {
      await page.goto(`${inject('serverUrl')}/tests/pages/render.html`);
      await page.waitForFunction('window.harnessReady === true');
      await body(page);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
      await browser.disconnect();
    }
  }

  it('draws while the catalogue loads and says so, then draws the catalogue’s stars once it is in', async () => {
    // The catalogue's request is held until the first frames have drawn without it.
    const held = [];
    await withCatalogueRequest((request) => held.push(request), async (page) => {
      const loading = await page.evaluate(async () => {
        const canvas = Object.assign(document.createElement('canvas'), { width: 64, height: 36 });
        window.loadingRenderer = window.blackHole.createBlackHole(canvas, { time: 0 });
        while (!window.loadingRenderer.render()) await new Promise((resolve) => requestAnimationFrame(resolve));
        return { ...window.loadingRenderer.stats };
      });
      expect(loading.sky).toBe('loading');
      expect(loading.stars).toBe(0);
      expect(loading.frames).toBeGreaterThan(0);
      expect(held.length).toBe(1);
      held[0].continue();
      const loaded = await page.evaluate(async () => {
        await window.loadingRenderer.ready;
        window.loadingRenderer.render();
        const stats = { ...window.loadingRenderer.stats };
        window.loadingRenderer.dispose();
        return stats;
      });
      expect(loaded.sky).toBe('catalog');
      expect(loaded.stars).toBe(41411);
      expect(loaded.skyError).toBe(null);
    });
  });

  it('says why when the catalogue cannot be loaded, and draws on without it', async () => {
    await withCatalogueRequest((request) => request.abort(), async (page) => {
      const stats = await page.evaluate(async () => {
        const canvas = Object.assign(document.createElement('canvas'), { width: 64, height: 36 });
        const renderer = window.blackHole.createBlackHole(canvas, { time: 0 });
        await renderer.ready;
        const drew = renderer.render();
        const result = { drew, ...renderer.stats };
        renderer.dispose();
        return result;
      });
      expect(stats.drew).toBe(true);
      expect(stats.sky).toBe('unavailable');
      expect(stats.skyError).toMatch(/sky/);
    });
  });
});
