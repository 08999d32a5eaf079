// Dragged frames from the ray table (src/physics/rayTable.js, shaders/rayTable.glsl):
// a Schwarzschild camera tilted, rolled, looking away, zoomed, falling and
// playing its orbit, drawn with its rays looked up in its radius's table,
// against the same camera marched afresh by a renderer with reuse: false.
// Every stored ray has the march's fate and crossing count, and every pixel
// the march's colour within 2/255, but where the march itself is off: a pixel
// or two a frame (measured) whose ray passes within 5e-4 rad of the photon
// sphere's, where the default march's crossing is 1e-3 off the exact one and
// the table's 1e-6 (the CPU's exact reference, src/physics/exact.js, says
// which is nearer at each such pixel).

import { describe, expect, it } from 'vitest';
import { cameraRay, orbitPosition } from '../../src/physics/camera.js';
import { exactRay } from '../../src/physics/exact.js';
import { impactParameter } from '../../src/physics/integrator.js';
import { firstCrossing, planeOf } from '../../src/physics/plane.js';
import { buildRayTable } from '../../src/physics/rayTable.js';
import { resolveScene } from '../../src/physics/scene.js';
import { tracePixel } from '../../src/physics/trace.js';
import { angleBetween, dot, length, normalize } from '../../src/physics/vec3.js';
import { usePage } from './harness.js';

const WIDTH = 96;
const HEIGHT = 54;
/** The share of pixels that may be more than 2/255 off on a colour channel, each where the table is the nearer exact (measured: 1 in 5184 at most). */
const OFF_SHARE = 0.001;

// The stars are off, as in the turned test: a point star's pixels follow the float32 march's own error near the shadow.
const CLASSIC = { time: 4, effects: { stars: false }, camera: { position: orbitPosition(20, 85), fov: 45 } };
const CASES = {
  'tilted (the orbit’s inclination)': [CLASSIC, 'tilted', [0.01, 0.3, -0.5]],
  'rolled about the line of sight': [CLASSIC, 'rolled', [0.2, -1.1]],
  'looking away from the hole': [{ ...CLASSIC, camera: { position: orbitPosition(8, 60, 10), fov: 90 } }, 'lookedAway', [0.4, 1.2]],
  'zoomed in and out': [CLASSIC, 'zoomed', [0.5, 1.3]],
  'falling (a new radius, the aberration before the look-up)': [{ time: 4, effects: { stars: false }, camera: { position: orbitPosition(8, 80, 20), motion: 'fall', fov: 80 } }, 'zoomed', [0.97, 0.5]],
  'playing an orbit tilted to the disk': [{ time: 4, effects: { stars: false }, camera: { position: orbitPosition(10, 85), motion: 'orbit', fov: 70 } }, 'orbited', [0.2, 1.5]],
};

/** The radius of the first crossing of the disk's annulus on pixel (x, y)'s exact ray, or null. */
function exactCrossing(scene, x, y) {
  const { direction } = cameraRay(scene.camera, WIDTH, HEIGHT, x + 0.5, y + 0.5);
  const origin = scene.camera.position;
  const plane = planeOf(origin, direction);
  const ray = exactRay({ r0: plane.r0, b: impactParameter(origin, direction).b, sr: dot(origin, direction) < 0 ? -1 : 1 });
  const { first, k } = firstCrossing(plane.e1, plane.e2, 0);
  for (let i = k; first + i * Math.PI < ray.phiTotal; i++) {
    const r = ray.radiusAtPhi(first + i * Math.PI);
    if (r >= scene.disk.inner && r <= scene.disk.outer) return r;
  }
  return null;
}

// One page for every test here: its module loads once.
const context = usePage('/tests/pages/dragged.html');

describe('a dragged Schwarzschild camera, from its radius’s ray table', () => {
  it.each(Object.keys(CASES))('%s: as if marched afresh', async (name) => {
    const [options, mode, steps] = CASES[name];
    const results = await context.page.evaluate((w, h, o, m, s) => window.draggedFrames(w, h, o, m, s), WIDTH, HEIGHT, options, mode, steps);
    expect(context.errors).toEqual([]);
    for (const result of results) {
      const label = `${mode} ${result.step}`;
      expect([result.kind, result.freshKind], label).toEqual(['table', 'march']);
      expect(result.fatesSeen[1] + result.fatesSeen[2], label).toBe(WIDTH * HEIGHT); // every ray escaped or fell in: none undecided or broken
      expect(result.fates, label).toBe(0);
      expect(result.crossings, label).toBe(0);
      expect(result.bytes, 'the table’s texture, counted').toBe(2 * 512 * 257 * 8);
      expect(result.difference.over2 / (WIDTH * HEIGHT), label).toBeLessThanOrEqual(OFF_SHARE);
      expect(result.difference.mean, label).toBeLessThan(0.02);
      const scene = resolveScene({ ...options, camera: result.camera });
      for (const { x, y, table, march } of result.off) {
        const exact = exactCrossing(scene, x, y);
        expect(exact, `${label} (${x}, ${y}) crosses the disk`).not.toBeNull();
        const error = (p) => Math.abs(Math.hypot(p[0], p[1]) - exact);
        expect(error(table), `${label} (${x}, ${y})`).toBeLessThan(error(march));
      }
    }
  });
});

/** A direction octahedrally encoded at float32 (shaders/gbuffer.glsl's octDecode). */
function octDecode(x, y) {
  const n = [x, y, 1 - Math.abs(x) - Math.abs(y)];
  if (n[2] < 0) [n[0], n[1]] = [(1 - Math.abs(y)) * Math.sign(x), (1 - Math.abs(x)) * Math.sign(y)];
  return normalize(n);
}

describe('the ray table’s GLSL against its CPU twin (lookupRay, float64)', () => {
  it('follows its twin as closely as the GLSL march follows its own: directions at infinity, first crossings', async () => {
    const [options, mode, steps] = CASES['tilted (the orbit’s inclination)'];
    const [result] = await context.page.evaluate((w, h, o, m, s) => window.draggedFrames(w, h, o, m, s, { targets: true }), WIDTH, HEIGHT, options, mode, [steps[1]]);
    expect(result.kind).toBe('table');
    const scene = resolveScene({ ...options, camera: result.camera });
    const table = buildRayTable(length(scene.camera.position), scene.quality);
    const onDisk = (trace) => trace.crossings.find((c) => c.r >= scene.disk.inner && c.r <= scene.disk.outer);
    // Per way of making the rays (the table, the march): each pixel's GLSL result against the same way's CPU twin.
    const errors = { table: { sky: [], crossing: [] }, march: { sky: [], crossing: [] } };
    for (let y = 0; y < HEIGHT; y++) {
      for (let x = 0; x < WIDTH; x++) {
        const cpu = { table: tracePixel(scene, WIDTH, HEIGHT, x + 0.5, y + 0.5, { table }), march: tracePixel(scene, WIDTH, HEIGHT, x + 0.5, y + 0.5) };
        if (cpu.table.march.steps !== 0) continue; // a ray the table leaves to the march
        const t = ((HEIGHT - 1 - y) * WIDTH + x) * 4;
        for (const way of ['table', 'march']) {
          const [directions, crossings] = result.stored[way];
          if (cpu[way].fate === 'escaped') errors[way].sky.push(angleBetween(octDecode(directions[t], directions[t + 1]), cpu[way].direction));
          const hit = onDisk(cpu[way]);
          if (hit) errors[way].crossing.push(Math.hypot(crossings[t] - hit.point[0], crossings[t + 1] - hit.point[2]) / hit.r);
        }
      }
    }
    const at = (values, q) => [...values].sort((a, b) => a - b)[Math.min(values.length - 1, Math.floor(q * values.length))];
    expect(errors.table.sky.length).toBeGreaterThan(0.5 * WIDTH * HEIGHT);
    expect(errors.table.crossing.length).toBeGreaterThan(0.1 * WIDTH * HEIGHT);
    // float32 against float64 (measured for both: median 9e-6 rad, the GPU's sine and cosine; worst 2.4e-5 and 2.8e-5).
    for (const kind of ['sky', 'crossing']) {
      for (const q of [0.5, 0.99, 1]) expect(at(errors.table[kind], q), `${kind} at ${q}`).toBeLessThan(1.25 * at(errors.march[kind], q) + 1e-6);
    }
  });
});
