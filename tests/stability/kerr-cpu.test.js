// The spinning hole's hard cases (tests/stability/cases.js, KERR_CAMERAS) on
// the CPU: over a grid of each camera's pixels the Kerr march (the shader's
// JS twin, through trace.js, 'default') stays finite, and its fate is the independent
// reference's (traceKerrRay, adaptive Dormand–Prince) or undecided: a march
// that runs out of steps says so instead of drawing a guess.

import { describe, expect, it } from 'vitest';
import { cameraRay } from '../../src/physics/camera.js';
import { toTetrad } from '../../src/physics/kerr.js';
import { traceKerrRay } from '../../src/physics/kerrRay.js';
import { resolveScene } from '../../src/physics/scene.js';
import { tracePixel } from '../../src/physics/trace.js';
import { KERR_CAMERAS } from './cases.js';

const [COLS, ROWS] = [16, 9];
const FATES = { escaped: 'escape', horizon: 'capture', undecided: 'undecided' };

describe('Kerr hard cases: finite, and right or undecided', () => {
  it.each(Object.keys(KERR_CAMERAS))('%s', (name) => {
    const scene = resolveScene(KERR_CAMERAS[name]);
    const camera = scene.kerr;
    let wrong = 0;
    let undecided = 0;
    for (let y = 0; y < ROWS; y++) {
      for (let x = 0; x < COLS; x++) {
        const { direction } = cameraRay(scene.camera, COLS, ROWS, x + 0.5, y + 0.5);
        const m = tracePixel(scene, COLS, ROWS, x + 0.5, y + 0.5); // the Kerr march, the spin's
        if (m.fate === 'escaped') expect(m.direction.every(Number.isFinite), `${x},${y}`).toBe(true);
        for (const c of m.crossings) expect(Number.isFinite(c.r) && c.direction.every(Number.isFinite), `${x},${y}`).toBe(true);
        const n = toTetrad(camera.axes, direction);
        const exact = traceKerrRay(scene.spin, camera.r, camera.theta, n, { tolerance: 1e-10 });
        if (FATES[m.fate] === 'undecided') undecided++;
        else if (exact.fate !== 'undecided' && FATES[m.fate] !== exact.fate) wrong++;
      }
    }
    expect(wrong).toBe(0);
    expect(undecided).toBeLessThanOrEqual(2); // measured: none
  });
});
