// The split frame against the single pass it replaces: a geometry pass into
// float targets, rerun only when the geometry changes, and shading passes
// that colour it; the fallback where the browser has no float targets; frames
// cut into slices by a frame budget; antialiasing; the baked disk texture.

import { describe, expect, it } from 'vitest';
import { usePage } from './harness.js';
import { diskTextureBytes, diskTextureSize } from '../../src/gl/textures/diskTexture.js';
import { milkyWayBytes, starTextureBytes } from '../../src/gl/textures/skyTextures.js';
import { buildStarIndex } from '../../src/physics/starIndex.js';
import { skyStars } from '../../src/sky/skyStars.js';
import { decodeSky } from '../../src/sky/catalog.js';
import { bakeSky } from '../../scripts/sky-data.mjs';
import { resolveScene } from '../../src/physics/scene.js';
import { orbitPosition } from '../../src/physics/orbit.js';

const FULL = { time: 4, camera: { position: orbitPosition(20, 85), fov: 45 } };
const SCENES = {
  'full disk, r0 = 20': FULL,
  'near camera, r0 = 6, 80°': { time: 2, camera: { position: orbitPosition(6, 80, 25), fov: 80 } },
  'far camera, r0 = 100, 10°': { time: 7, camera: { position: orbitPosition(100, 82, -15), fov: 10 } },
  'edge-on, thick disk': { time: 1, disk: { halfThickness: 0.4 }, camera: { position: orbitPosition(15, 90), fov: 50 } },
  'falling camera at r0 = 3': { time: 2, camera: { position: orbitPosition(3, 80), fov: 90, motion: 'fall' } },
  'orbiting camera at r0 = 6, thin disk, no volume': { time: 3, effects: { diskVolume: false }, camera: { position: orbitPosition(6, 84), fov: 70, motion: 'orbit' } },
  'straight rays': { ...FULL, effects: { lensing: false } },
  // A spinning hole: the shading pass takes each pixel's photon (ξ, E_cam) from the camera again, for g.
  'spin 0.998, r0 = 20': { ...FULL, spin: 0.998 },
  'spin −0.9, edge-on': { time: 1, spin: -0.9, camera: { position: orbitPosition(15, 90), fov: 50 } },
  'spin 0.9, the camera moving at 0.5 c': { time: 2, spin: 0.9, camera: { position: orbitPosition(8, 84, 20), velocity: [0.3, 0, -0.4], fov: 70 } },
};
/** The bound for the split against the single pass, per colour channel, in 1/255 (measured 0–1). */
const MAX = 2;
const MEAN = 0.2;
/**
 * The two paths measure a pixel's footprint on the sky differently by design (the split from its
 * four neighbours' stored directions, one pass from its 2×2 quad's derivatives: shaders/footprint.glsl),
 * and the sky is read over that footprint: a point star's pixels differ between them where the lens
 * changes fast, and so does the Milky Way's mip level at its contours' edges (measured: up to 15/255
 * from a camera falling at r0 = 3). They are compared with the sky off; the stars' light between the
 * two paths is compared in tests/browser/sky.test.js.
 */
const noSky = (options) => ({ ...options, effects: { ...options.effects, stars: false, galaxy: false } });

describe('the split frame', () => {
  const context = usePage('/tests/pages/split.html');

  // A scene's four presets one after another: they share its programs (the step rule is uniforms).
  const cases = Object.keys(SCENES).flatMap((scene) => ['draft', 'default', 'high', 'reference'].map((quality) => [quality, scene]));
  it.each(cases)('equals the single pass (%s, %s)', async (quality, scene) => {
    const result = await context.page.evaluate((o) => window.splitAgainstSingle(128, 72, o), noSky({ ...SCENES[scene], quality }));
    expect(result.split.path).toBe('split');
    expect(result.single.path).toBe('single');
    expect(result.difference.max).toBeLessThanOrEqual(MAX);
    expect(result.difference.mean).toBeLessThanOrEqual(MEAN);
    expect(context.errors).toEqual([]);
  });

  it('draws every preset of the plane march with the same programs, the geometry marched again with each one’s step', async () => {
    const steps = await context.page.evaluate((o) => window.presetSwitch(48, 27, o), noSky(FULL));
    expect(steps.map((s) => s.quality)).toEqual(['draft', 'default', 'high', 'reference', 'seed', 'draft']);
    expect(steps[0].made).toBeGreaterThan(0);
    // default, high, reference: no program made; the seed's Verlet march one of its own; back to draft, none.
    expect(steps.map((s) => s.made > 0)).toEqual([true, false, false, false, true, false]);
    expect(steps.map((s) => s.geometry)).toEqual([1, 2, 3, 4, 4, 5]); // the seed draws in one pass
    for (const s of steps) expect(s.key.startsWith(`${s.quality}/`), s.key).toBe(true);
    // Each step rule's own picture: draft's coarse steps are not default's.
    expect(steps[0].sum).not.toBe(steps[1].sum);
    expect(steps[5].sum).toBe(steps[0].sum);
  });

  it('is not used by the Verlet preset, nor for the fate, direction and shift outputs, and says why', async () => {
    const seed = await context.page.evaluate((o) => window.splitAgainstSingle(32, 18, o), { ...FULL, quality: 'seed' });
    expect(seed.split.path).toBe('single');
    expect(seed.split.pathReason).toMatch(/Verlet/);
    for (const output of ['fate', 'direction', 'shift']) {
      const other = await context.page.evaluate((o) => window.splitAgainstSingle(32, 18, o), { ...FULL, output });
      expect(other.split.path).toBe('single');
      expect(other.split.pathReason).toBe(`output '${output}'`);
      expect(other.difference.max).toBe(0);
    }
  });

  it('runs its geometry and sky passes once for a hundred frames with the camera at rest, again when the camera changes, and the sky pass alone when the sky does', async () => {
    const result = await context.page.evaluate(() => window.stillCamera());
    expect(result.still).toEqual({ geometry: 1, sky: 1, shading: 100 });
    expect(result.moved).toEqual({ geometry: 2, sky: 2, shading: 102 });
    // The stars are looked up in the sky pass: switching them off runs it once more, and marches nothing.
    expect(result.sky).toEqual({ geometry: 2, sky: 3 });
    expect(result.shading).toBe(2); // beaming acts in the shading pass alone
    // The rays pass: drawn while its query has not answered, then skipped (no ray here crosses
    // the disk more than three times); with antialiasing the edges need it every frame.
    expect(result.rays.during).toBeGreaterThan(0);
    expect(result.rays.after - result.rays.during).toBeLessThanOrEqual(3);
    expect(result.rays.antialiased).toBe(5);
  });

  it('says how much GPU memory it holds: the geometry targets, the baked textures', async () => {
    const [w, h] = [64, 36];
    const result = await context.page.evaluate((width, height, o) => window.bytesHeld(width, height, o), w, h, FULL);
    const disk = diskTextureSize(resolveScene(FULL).diskShape, result.maxTextureSize);
    // The disk's texture (RGBA8), the catalogue's stars and the Milky Way (the procedural band's texture is not made).
    const catalogue = decodeSky(bakeSky());
    const entries = buildStarIndex(skyStars(resolveScene(FULL).sky, catalogue)).entries;
    const textures = diskTextureBytes(disk, false) + starTextureBytes(entries) + milkyWayBytes(catalogue.faceSize);
    // Four RGBA32F targets and the sky's RGBA16F.
    const perPixel = 4 * 16 + 8;
    expect(result.split).toBe(w * h * perPixel + textures);
    expect(result.doubled).toBe(4 * w * h * perPixel + textures);
    expect(result.single).toBe(textures); // one pass: no geometry targets
    // 'filtered': the disk's texture in RG16F (4 bytes a texel still) with its mip levels.
    const filtered = await context.page.evaluate((width, height, o) => window.bytesHeld(width, height, o), w, h, { ...FULL, textures: 'filtered' });
    const withMips = textures - diskTextureBytes(disk, false) + diskTextureBytes(disk, true);
    expect(diskTextureBytes(disk, true)).toBeGreaterThan(1.33 * diskTextureBytes(disk, false));
    expect([filtered.split, filtered.single]).toEqual([w * h * perPixel + withMips, withMips]);
  });

  it('falls back to the single pass without EXT_color_buffer_float, with the same picture', async () => {
    const result = await context.page.evaluate((o) => window.withoutFloatTargets(96, 54, o), noSky(FULL));
    expect(result.fallback.path).toBe('single');
    expect(result.fallback.pathReason).toBe('no EXT_color_buffer_float');
    expect(result.split.path).toBe('split');
    expect(result.difference.max).toBeLessThanOrEqual(MAX);
    expect(result.difference.mean).toBeLessThanOrEqual(MEAN);
  });

  it.each([['split', FULL], ['single', { ...FULL, quality: 'seed' }]])('cut into slices by a frame budget (%s), shows nothing until done, then the unsliced frame', async (path, options) => {
    const result = await context.page.evaluate((o) => window.slicedFrame(64, 36, o, 1), options);
    expect(result.path).toBe(path);
    expect(result.slices).toBeGreaterThan(2);
    expect(result.calls).toBeGreaterThanOrEqual(result.slices);
    expect(result.untouchedUntilDone).toBe(true);
    expect(result.difference.max).toBe(0);
  });

  it('finishes a sliced frame with the options it began with, then says there is more to draw', async () => {
    const result = await context.page.evaluate((o) => window.changedWhileSliced(64, 36, o, 1), FULL);
    expect(result.shown).toBe(2);
    expect(result.firstPending).toBe(true); // the exposure changed while it was drawn
    expect(result.secondPending).toBe(false);
    expect(result.firstIsOld).toBe(0);
    expect(result.secondIsNew).toBe(0);
  });

  it('antialiases only the edges, on request, and leaves the options as they were', async () => {
    const result = await context.page.evaluate((o) => window.antialiasing(192, 108, o), FULL);
    expect(result.refinedStats).toBe(true);
    expect(result.optionsAfter).toBe(false);
    expect(result.statsAfter).toBe(false);
    expect(result.plainAgain).toBe(0);
    // Measured: 1165 of 20736 pixels, 111 of them inside a 5×5 block of one fate (crossing-count and sweep edges).
    expect(result.changed).toBeGreaterThan(0.02 * result.pixels);
    expect(result.changed).toBeLessThan(0.1 * result.pixels);
    expect(result.changedInsideUniform).toBeLessThan(0.2 * result.changed);
  });

  it('bakes the disk’s and the galactic band’s noise so that the picture stays the procedural one', async () => {
    const result = await context.page.evaluate((o) => window.bakedAgainstProcedural(192, 108, o), FULL);
    expect(result.key).toMatch(/\/procedural$/);
    // Measured (the disk at 3 texels per cell of its finest octave, the band's cube map 256² a face): max 1/255, mean 0.01/255.
    expect(result.difference.max).toBeLessThanOrEqual(1);
    expect(result.difference.mean).toBeLessThan(0.05);
    // The procedural band alone (the catalogue's Milky Way is no noise), twenty times brighter than it is drawn: measured max 1/255, mean 0.016/255.
    const band = await context.page.evaluate((o) => window.bakedAgainstProcedural(320, 180, o), { time: 1, exposure: 20, effects: { disk: false, stars: false }, sky: { galaxy: 'procedural' }, camera: { position: [0, 3, 20], fov: 90 } });
    expect(band.difference.max).toBeLessThanOrEqual(1);
    expect(band.difference.mean).toBeLessThan(0.05);
  });

  it('frees every GL object it made', async () => {
    const result = await context.page.evaluate(() => window.splitLeaks());
    expect(result.during.Texture).toBeGreaterThanOrEqual(7); // 4 geometry targets, the disk's texture, the band's cube map, the sliced frame's target
    expect(result.after).toEqual(result.before);
    expect(context.errors).toEqual([]);
  });
});
