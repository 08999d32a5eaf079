// The Kerr march at spin 0 draws the Schwarzschild frame. Through the
// test-only key of src/physics/scene.js (KERR_MARCH_AT_REST: no option reaches
// it) a hole at rest is drawn by shaders/kerr.glsl, and held to the same scene
// drawn by the Schwarzschild march (plane.glsl), float32 on SwiftShader:
// - fates: equal, but for a 1-px band at the fate image's edges;
// - directions at infinity: within the two marches' own difference. They are
//   not the same arithmetic: the plane march rebuilds a ray's direction from
//   its azimuth φ exactly, the Kerr march integrates it (n̂″ = −b² n̂ at spin
//   0, RK4 in Mino time), so they differ by RK4's phase error at the preset's
//   step, which float32 then rounds. Measured max: 3.0e-4 rad at 'draft',
//   1.3e-4 at 'default' and 'high' (the 16-bit output's own step is ~2e-5);
// - colour, off the band: measured 1/255 on all but 0–1% of the pixels and at
//   most 5/255 (at 'draft'; 2–4 at the others), where a crossing a hair away
//   samples the disk's texture elsewhere.
// What spin 0 compiles (none of the Kerr code) is tests/unit/spin-zero.test.js.

import { describe, expect, it } from 'vitest';
import { decodeDirection } from '../../src/physics/encode.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { angleBetween } from '../../src/physics/vec3.js';
import { renderInPage, usePage } from './harness.js';

const WIDTH = 96;
const HEIGHT = 54;
const MAX_ANGLE = { draft: 6e-4, default: 3e-4, high: 3e-4 };
const MAX_COLOUR = 6;
/** Share of the pixels off the band whose colour may differ by more than 1/255. */
const MAX_OVER_ONE = 0.02;

// The colours are compared with the stars off: a point star's pixels follow each pixel's footprint,
// which the two marches' difference of directions (MAX_ANGLE, compared above for every escaped ray)
// moves by up to a tenth of a pixel a step near the shadow. The Milky Way stays.
const STARS_OFF = { stars: false };
const SCENES = {
  'classic view, default': { time: 3, effects: STARS_OFF, camera: { position: orbitPosition(20, 85) } },
  'classic view, draft': { time: 3, effects: STARS_OFF, quality: 'draft', camera: { position: orbitPosition(20, 85) } },
  'tilted, high': { time: 3, effects: STARS_OFF, quality: 'high', camera: { position: orbitPosition(16, 70, 25), fov: 50 } },
  'near camera r0 = 6': { time: 3, effects: STARS_OFF, camera: { position: orbitPosition(6, 75, 30), fov: 90 } },
  'edge-on, thick disk': { time: 1, effects: STARS_OFF, disk: { halfThickness: 0.4 }, camera: { position: orbitPosition(15, 90), fov: 50 } },
  'camera moving at 0.5 c': { time: 2, effects: STARS_OFF, camera: { position: orbitPosition(8, 84, 20), velocity: [0.3, 0, -0.4], fov: 70 } },
};

const word = (image, i) => image.data[i * 4] | (image.data[i * 4 + 1] << 8) | (image.data[i * 4 + 2] << 16);

/** Pixels with another class among their 8 neighbours in the fate image. */
function fateBand(fates) {
  const band = new Uint8Array(WIDTH * HEIGHT);
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      const i = y * WIDTH + x;
      for (let dy = -1; dy <= 1; dy++) {
        for (let dx = -1; dx <= 1; dx++) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < WIDTH && ny < HEIGHT && word(fates, ny * WIDTH + nx) !== word(fates, i)) band[i] = 1;
        }
      }
    }
  }
  return band;
}

describe('the Kerr march at spin 0', () => {
  const context = usePage();

  it.each(Object.keys(SCENES))('draws the Schwarzschild frame: %s', async (name) => {
    const scene = SCENES[name];
    const draw = (output, kerrAtRest) => renderInPage(context.page, WIDTH, HEIGHT, { ...scene, output }, { kerrAtRest });
    const [fates, kerrFates] = [await draw('fate', false), await draw('fate', true)];
    expect(fates.stats.programKey).toMatch(/\/static[/+]/);
    expect(kerrFates.stats.programKey).toMatch(/\/zamo[/+]/); // the Kerr march's camera, the static observer at rest
    const band = fateBand(fates);
    const interior = [];
    for (let i = 0; i < WIDTH * HEIGHT; i++) if (!band[i] && word(fates, i) !== word(kerrFates, i)) interior.push(i);
    expect(interior).toEqual([]);

    const [directions, kerrDirections] = [await draw('direction', false), await draw('direction', true)];
    let worst = 0;
    let escaped = 0;
    for (let i = 0; i < WIDTH * HEIGHT; i++) {
      if (band[i] || fates.data[i * 4 + 2] !== 255) continue;
      escaped++;
      worst = Math.max(worst, angleBetween(decodeDirection(...directions.data.subarray(i * 4, i * 4 + 4)), decodeDirection(...kerrDirections.data.subarray(i * 4, i * 4 + 4))));
    }
    expect(escaped).toBeGreaterThan(WIDTH * HEIGHT * 0.3);
    expect(worst).toBeLessThanOrEqual(MAX_ANGLE[scene.quality ?? 'default']);

    const [colour, kerrColour] = [await draw('color', false), await draw('color', true)];
    let over = 0;
    let off = 0;
    let max = 0;
    for (let i = 0; i < WIDTH * HEIGHT; i++) {
      if (band[i]) continue;
      off++;
      const d = Math.max(...[0, 1, 2].map((c) => Math.abs(colour.data[i * 4 + c] - kerrColour.data[i * 4 + c])));
      max = Math.max(max, d);
      if (d > 1) over++;
    }
    expect(max).toBeLessThanOrEqual(MAX_COLOUR);
    expect(over / off).toBeLessThanOrEqual(MAX_OVER_ONE);
    expect(context.errors).toEqual([]);
  });
});
