// The stability suite on the CPU: the hard cases of ray tracing around a
// black hole through traceRay, the pixel's trace (trace.js) and the exact reference. Nothing may
// come back NaN or infinite, and fates are right or reported undecided.

import { describe, expect, it } from 'vitest';
import {
  B_CRIT, PRESET_NAMES, QUALITY_PRESETS, exactFate, exactRay, orbitPosition, resolveScene, shadowAngularRadius, tracePixel, traceRay,
} from '../../src/physics/index.js';
import { shearClocks, SHEAR_PERIOD } from '../../src/gl/frame/shear.js';
import { DISK_TIME_SCALE } from '../../src/physics/constants.js';
import { allFinite } from './scan.js';

/** An inward ray from (0, 0, r0) in the x–z plane with impact parameter b (coordinate direction). */
function rayWithB(r0, b) {
  const sinTheta = 1 / (r0 * Math.sqrt(1 / (b * b) + 1 / r0 ** 3));
  return { origin: [0, 0, r0], direction: [sinTheta, 0, -Math.sqrt(1 - sinTheta * sinTheta)] };
}

/** Every pixel of a coarse grid through the camera, as the renderer traces it (trace.js), each with its path. */
function traceGrid(camera, quality, width = 24, height = 14) {
  const scene = resolveScene({ camera, quality });
  const traces = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) traces.push({ trace: tracePixel(scene, width, height, x + 0.5, y + 0.5, { record: true }) });
  }
  return traces;
}

describe('impact parameters within 1e-6 of bc', () => {
  const guarded = PRESET_NAMES.filter((name) => QUALITY_PRESETS[name].fateGuard);
  it.each(guarded)("'%s' is right or undecided, never NaN", (quality) => {
    for (const r0 of [6, 20, 200]) {
      for (const delta of [-1e-6, -1e-7, -1e-9, 1e-9, 1e-7, 1e-6]) {
        const { origin, direction } = rayWithB(r0, B_CRIT * (1 + delta));
        const trace = traceRay(origin, direction, { quality, record: true });
        expect(allFinite(trace), `r0=${r0} δ=${delta}`).toBe(true);
        const right = exactFate(r0, true, trace.b);
        expect([right, 'undecided'], `r0=${r0} δ=${delta}`).toContain(trace.fate);
      }
    }
  });

  it("'seed' (no guard, the baseline) stays finite even where its fate is wrong", () => {
    const { origin, direction } = rayWithB(20, B_CRIT * (1 - 1e-6));
    expect(allFinite(traceRay(origin, direction, { quality: 'seed', record: true }))).toBe(true);
  });

  it('the exact reference stays finite and ordered on both sides', () => {
    for (const eps of [1e-6, 1e-9, 1e-12]) {
      const out = exactRay({ r0: 20, eps, sr: -1 });
      expect(out.fate).toBe('escape');
      expect(Number.isFinite(out.phiTotal)).toBe(true);
      const fall = exactRay({ r0: 20, eps: -eps, sr: -1 });
      expect(fall.fate).toBe('capture');
      expect(Number.isFinite(fall.phiTotal)).toBe(true);
    }
  });
});

describe('hard cameras', () => {
  const cases = {
    'r0 = 1.01 (just outside the horizon)': { position: [0, 0.2, 1.0], fov: 90 },
    'r0 = 1.2 (inside the photon sphere)': { position: orbitPosition(1.2, 80), fov: 120 },
    'r0 = 1.49': { position: orbitPosition(1.49, 80), fov: 120 },
    'r0 = 1.5 exactly': { position: [0, 0, 1.5], fov: 120 },
    'r0 = 2.5 (inside the disk’s inner edge)': { position: orbitPosition(2.5, 88), fov: 100 },
    'in the disk plane': { position: [0, 0, 20], fov: 60 },
    'inside the disk slab': { position: [0, 0.05, 8], fov: 70 },
    'on the axis looking down it': { position: [0, 20, 0], up: [0, 0, -1], fov: 40 },
    'r0 = 1e3': { position: orbitPosition(1e3, 80, 30), fov: 1 },
    'r0 = 1e4': { position: orbitPosition(1e4, 80, 30), fov: 0.1 },
    'narrow 1° field on the photon ring': { position: orbitPosition(20, 80), target: [0, 2.7, 0], fov: 1 },
    'wide 150° field': { position: orbitPosition(12, 80), fov: 150 },
  };
  it.each(Object.keys(cases))('%s: every ray finite, fates right or undecided', (name) => {
    const camera = { target: [0, 0, 0], up: [0, 1, 0], ...cases[name], model: 'static' };
    for (const { trace } of traceGrid(camera, 'default')) {
      expect(allFinite(trace)).toBe(true);
      expect(['horizon', 'escaped', 'undecided']).toContain(trace.fate);
    }
  });

  it('the shadow formula holds at every close radius, continuous through r0 = 1.5', () => {
    const radii = [1.01, 1.2, 1.49, 1.5, 1.51, 2.5, 1e3, 1e4];
    const psi = radii.map((r0) => shadowAngularRadius(r0));
    expect(psi.every(Number.isFinite)).toBe(true);
    expect(psi[3]).toBeCloseTo(Math.PI / 2, 12);
    // sin ψ peaks at 1 there, so ψ has a kink (slope ±1.2 per unit r0) but no jump.
    expect(Math.abs(psi[2] - psi[3])).toBeLessThan(0.015);
    expect(Math.abs(psi[4] - psi[3])).toBeLessThan(0.015);
    expect(psi[6]).toBeCloseTo(Math.asin((B_CRIT * Math.sqrt(1 - 1e-3)) / 1e3), 14);
  });
});

describe('a long animation', () => {
  // The disk texture's clocks are wrapped in double precision before they reach
  // the float32 shader; without that, Ω·t at t = 1e7 s keeps no digits of phase.
  it('keeps the shear clocks in range and exactly periodic after 1e7 s', () => {
    const period = SHEAR_PERIOD / DISK_TIME_SCALE;
    for (const t of [0, 12.5, 1e4, 1e7, 1e9]) {
      const { times, weights } = shearClocks(t);
      for (const x of times) expect(x >= 0 && x < SHEAR_PERIOD).toBe(true);
      expect(weights[0] + weights[1]).toBeCloseTo(1, 12);
    }
    const a = shearClocks(12.5);
    const b = shearClocks(12.5 + 1e5 * period);
    for (let i = 0; i < 2; i++) expect(b.times[i]).toBeCloseTo(a.times[i], 6);
  });
});
