// The ray table (src/physics/rayTable.js): a camera radius's family of paths
// marched once and looked up. Against the exact reference on the benchmark's
// own measure (bench/accuracy.js: the sky's error on screen, the crossings'
// radii), on the benchmark's scenes and on fresh random cameras; against the
// preset's per-pixel march it stands in for (same fate, same crossings);
// and the rays it leaves to the march.

import { describe, expect, it } from 'vitest';
import { measureAccuracy } from '../../bench/accuracy.js';
import { BENCH_SCENES } from '../../bench/scenes.js';
import { orbitPosition } from '../../src/physics/camera.js';
import { B_CRIT } from '../../src/physics/constants.js';
import { exactFate, impactParameter } from '../../src/physics/integrator.js';
import { marchPlane } from '../../src/physics/plane.js';
import { resolveQuality } from '../../src/physics/presets.js';
import {
  TABLE_GUARD, TABLE_MIN_RADIUS, TABLE_RADIAL, TABLE_ROWS, TABLE_WIDTH, buildRayTable, criticalAngle, lookupRay,
} from '../../src/physics/rayTable.js';
import { angleBetween } from '../../src/physics/vec3.js';
import { buildPays } from '../../src/gl/frame/reuse.js';

/** The README's error bound for 'default', on screen. */
const LIMIT = 1e-5;
const RULE = resolveQuality('default');

/** A small seeded generator (mulberry32), so a failure can be run again. */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A ray from radius r0 at angle ψ from the outward radial, in a plane of random tilt. */
function rayAt(r0, psi, next) {
  const th = Math.acos(2 * next() - 1);
  const ph = 2 * Math.PI * next();
  const e1 = [Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)];
  const a = [-e1[2], 0, e1[0]].map((x) => x / Math.hypot(e1[0], e1[2]));
  const b = [e1[1] * a[2] - e1[2] * a[1], e1[2] * a[0] - e1[0] * a[2], e1[0] * a[1] - e1[1] * a[0]];
  const tilt = 2 * Math.PI * next();
  const t = a.map((x, k) => Math.cos(tilt) * x + Math.sin(tilt) * b[k]);
  return { origin: e1.map((x) => x * r0), direction: e1.map((x, k) => Math.cos(psi) * x + Math.sin(psi) * t[k]) };
}

describe('the ray table against the exact reference, on the benchmark’s measure', () => {
  it.each(Object.keys(BENCH_SCENES))('%s: the sky within %s rad on screen and the crossings’ radii within it, relative', (name) => {
    const grid = { width: 40, height: 24 };
    const table = measureAccuracy(BENCH_SCENES[name], 'default', { ...grid, table: true });
    const march = measureAccuracy(BENCH_SCENES[name], 'default', grid);
    expect(table.sky.count).toBeGreaterThan(grid.width * grid.height * 0.3);
    expect(table.crossing0.count).toBeGreaterThan(grid.width * grid.height * 0.1);
    // Every pixel of these scenes but a handful near the shadow's edge came from the table, unmarched.
    expect(table.steps.mean).toBeLessThan(0.02 * march.steps.mean);
    for (const key of ['sky', 'crossing0', 'crossing1']) expect(table[key].max, key).toBeLessThan(LIMIT);
    // The sky as accurate as the march it stands in for; the crossings (its rows land on finer steps) more so.
    expect(table.sky.max).toBeLessThan(1.1 * march.sky.max);
    expect(table.crossing0.max).toBeLessThan(march.crossing0.max);
  });

  it('on fresh random cameras: any radius from 2 to 100, any orientation, at rest or orbiting: the march’s sky error, crossings within it', () => {
    const next = random(20261221);
    let rays = 0;
    for (let i = 0; i < 6; i++) {
      const r0 = 2 * 50 ** next();
      const scene = {
        camera: {
          position: orbitPosition(r0, 10 + 160 * next(), 360 * next()),
          target: [4 * next() - 2, 4 * next() - 2, 4 * next() - 2],
          fov: 20 + 70 * next(),
          ...(r0 > 4 && next() < 0.5 ? { motion: 'orbit' } : {}),
        },
      };
      const m = measureAccuracy(scene, 'default', { width: 24, height: 14, table: true });
      const march = measureAccuracy(scene, 'default', { width: 24, height: 14 });
      rays += m.sky.count + m.crossing0.count;
      // The sky's error is the march's (its rows' sweeps are the preset's march): off the benchmark's
      // scenes that can pass 1e-5 a little (1.08e-5 here for one camera); the table adds nothing to it.
      expect(m.sky.max, JSON.stringify(scene)).toBeLessThan(Math.max(LIMIT, 1.05 * march.sky.max));
      for (const key of ['crossing0', 'crossing1']) expect(m[key].max, `${JSON.stringify(scene)} ${key}`).toBeLessThan(LIMIT);
    }
    expect(rays).toBeGreaterThan(500);
  });
});

describe('the ray table stands in for the per-pixel march', () => {
  // How near the table's sky follows the march's: its rows are the preset's marches, interpolated,
  // and the march's own error varies from ray to ray by a share of itself (at r0 = 1.02 that error
  // is 2e-4 rad against the exact sky, both measured; elsewhere 1e-5 or less).
  it.each([[20, 2e-6], [6, 2e-6], [2.5, 2e-6], [1.3, 2e-6], [TABLE_MIN_RADIUS, 5e-6]])('at r0 = %s: the exact fate, and the march’s sky (within %s rad) and crossings', (r0, skyTolerance) => {
    const table = buildRayTable(r0, RULE);
    const next = random(Math.round(r0 * 1000));
    const psiCrit = criticalAngle(r0);
    let served = 0;
    for (let i = 0; i < 600; i++) {
      // Half spread over every angle, half within 0.01 rad of the critical one.
      const psi = i % 2 ? Math.PI * next() : psiCrit + 0.02 * (next() - 0.5) * next();
      const { origin, direction } = rayAt(r0, psi, next);
      const found = lookupRay(table, origin, direction);
      if (!found) continue;
      served += 1;
      const { b } = impactParameter(origin, direction);
      expect(found.fate).toBe(exactFate(r0, psi > Math.PI / 2, b));
      const marched = marchPlane(origin, direction, RULE, { maxSteps: 4000 });
      expect(found.fate).toBe(marched.fate);
      // Far from bc both are the preset's path to ~1e-6; near it the march's own error grows (its sky 1e-3 at |b/bc − 1| = 1e-4).
      if (Math.abs(b / B_CRIT - 1) < 0.02) continue;
      if (found.skyDirection) expect(angleBetween(found.skyDirection, marched.skyDirection)).toBeLessThan(skyTolerance);
      // Where a disk could be (1.5 < r ≤ 40: the march also lists a crossing it lands on inside the horizon).
      const near = (list) => list.filter((c) => c.r > 1.5 && c.r < 40);
      expect(near(found.diskCrossings).length).toBe(near(marched.diskCrossings).length);
    }
    expect(served).toBeGreaterThan(500);
  });
});

describe('what the table leaves to the march', () => {
  const r0 = 20;
  const table = buildRayTable(r0, RULE);
  const psiCrit = criticalAngle(r0);
  const next = random(7);

  it('a ray within TABLE_GUARD of the critical angle, whose fate the march’s own fate guard decides', () => {
    for (const offset of [0.5 * TABLE_GUARD, -0.9 * TABLE_GUARD, 1e-9]) {
      const { origin, direction } = rayAt(r0, psiCrit + offset, next);
      expect(lookupRay(table, origin, direction)).toBeNull();
    }
    const { origin, direction } = rayAt(r0, psiCrit + 2 * TABLE_GUARD, next);
    expect(lookupRay(table, origin, direction)?.fate).toBe('horizon');
  });

  it('a ray within TABLE_RADIAL of a radius, in or out, and one along it', () => {
    for (const psi of [0, 0.5 * TABLE_RADIAL, Math.PI - 0.5 * TABLE_RADIAL, Math.PI]) {
      const { origin, direction } = rayAt(r0, psi, next);
      expect(lookupRay(table, origin, direction)).toBeNull();
    }
  });

  it('its rows nearest bc wind about twice round the photon sphere, less than the 5π the shader’s crossings loop covers', () => {
    const sweep = (t, side, row) => t.data[(side * TABLE_ROWS + row) * TABLE_WIDTH * 2];
    for (const side of [0, 1]) {
      expect(sweep(table, side, 0)).toBeGreaterThan(3 * Math.PI);
      for (let row = 1; row < TABLE_ROWS; row++) expect(sweep(table, side, row)).toBeLessThan(sweep(table, side, row - 1));
    }
    for (const quality of ['draft', 'default', 'high']) {
      for (const radius of [TABLE_MIN_RADIUS, 1.3, 1.5, 3, 100, 1000]) {
        const t = buildRayTable(radius, resolveQuality(quality));
        expect(Math.max(sweep(t, 0, 0), sweep(t, 1, 0)), `${quality} at ${radius}`).toBeLessThan(4 * Math.PI);
      }
    }
  });

  it('refuses a camera at or inside the horizon’s edge, or so far that the shadow is a pixel, and a ray from another radius', () => {
    expect(() => buildRayTable(1.01, RULE)).toThrow(/r0 must lie in \[1.02, 2000\], got 1.01/);
    expect(() => buildRayTable(2001, RULE)).toThrow(/got 2001/);
    expect(buildRayTable(2000, RULE).keys.step.every((step) => step > 0)).toBe(true);
    expect(() => buildRayTable(Number.NaN, RULE)).toThrow(RangeError);
    expect(() => lookupRay(table, [0, 0, 21], [1, 0, 0])).toThrow(/the table is for r0 = 20/);
  });
});

describe('whether a new radius builds a table or marches (src/gl/frame/reuse.js)', () => {
  it('builds where the march costs more than building and reading the table, or where nothing is learnt yet', () => {
    expect(buildPays({ buildMs: null, tableMs: undefined, marchMs: undefined })).toBe(true);
    expect(buildPays({ buildMs: 20, tableMs: undefined, marchMs: undefined })).toBe(true);
    // SwiftShader at 960×540: a 300 ms march against a 20 ms build and a 70 ms look-up.
    expect(buildPays({ buildMs: 20, tableMs: 70, marchMs: 300 })).toBe(true);
    // A fast GPU: a 4 ms march against the same build.
    expect(buildPays({ buildMs: 20, tableMs: 1, marchMs: 4 })).toBe(false);
    expect(buildPays({ buildMs: 3, tableMs: undefined, marchMs: 4 })).toBe(true);
  });
});
