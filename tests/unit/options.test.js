// Option validation: every bad input gets an error that names the option and
// what it accepts. (The browser tests check the same through createBlackHole.)
import { describe, expect, it } from 'vitest';
import { DEFAULT_OPTIONS, mergeOptions, resolveScene, validateOptions } from '../../src/physics/scene.js';
import { ATTRIBUTE_TABLE, parseAttributes, parseEffects, readAttribute } from '../../src/gl/element/attributes.js';

const check = (partial) => validateOptions(mergeOptions(DEFAULT_OPTIONS, partial));

describe('renderer options', () => {
  it('accept the defaults and resolve the scene', () => {
    const scene = check({});
    expect(scene.quality.name).toBe('default');
    expect(scene.cameraModel).toBe('static');
    expect(check({ quality: 'seed' }).cameraModel).toBe('coordinate');
    expect(check({ quality: 'seed', camera: { model: 'static' } }).cameraModel).toBe('static');
  });

  it.each([
    [{ quality: 'ultra' }, /quality: unknown preset "ultra"; expected one of 'seed', 'draft', 'default', 'high'/],
    [{ effects: { lensflare: true } }, /effects: unknown option "lensflare"; expected one of 'lensing', 'disk'/],
    [{ effects: { disk: 'yes' } }, /effects.disk: expected true or false/],
    [{ camera: { position: [0, 0, 0.5] } }, /camera.position: r = 0.5 is inside the horizon/],
    [{ camera: { position: [0, NaN, 20] } }, /camera.position: expected three finite numbers/],
    [{ camera: { position: [0, 0, Infinity] } }, /camera.position: expected three finite numbers/],
    [{ camera: { target: [0, 0, 20], position: [0, 0, 20] } }, /zero-length view direction/],
    [{ camera: { up: [0, 0, 1], position: [0, 0, 20] } }, /camera.up: must not be parallel/],
    [{ camera: { fov: 180 } }, /camera.fov: must lie in \(0, 180\)/],
    [{ camera: { fov: '45' } }, /camera.fov: expected a finite number/],
    [{ camera: { model: 'pinhole' } }, /camera.model: unknown model "pinhole"; expected one of 'static', 'coordinate'/],
    [{ output: 'depth' }, /output: unknown output "depth"; expected one of 'color', 'fate', 'direction'/],
    [{ exposure: -1 }, /exposure: must lie in \(0, 1000000\)/],
    [{ time: NaN }, /time: expected a finite number/],
    [{ disk: { outer: 2 } }, /disk.outer/],
    [{ pixelRatio: 0 }, /pixelRatio/],
    [{ colour: 'red' }, /options: unknown option "colour"/],
    [{ camera: { velocity: [0.8, 0.8, 0] } }, /camera.velocity: \|β\| must be below 1/],
    [{ camera: { velocity: [0, NaN, 0] } }, /camera.velocity: expected three finite numbers/],
    [{ camera: { motion: 'warp' } }, /camera.motion: unknown motion "warp"; expected one of 'static', 'orbit', 'orbit-retrograde', 'fall', 'drop'/],
    [{ camera: { motion: 'orbit', position: [0, 0, 1.4] } }, /no circular orbit at r = 1.4/],
    [{ camera: { motion: 'orbit', position: [0, 20, 0], up: [0, 0, 1] } }, /axis/],
    [{ camera: { motion: 'fall', velocity: [0, 0, -0.1] } }, /camera.velocity or camera.motion, not both/],
    [{ quality: 'seed', camera: { motion: 'fall' } }, /a moving camera needs the 'static' camera model \(the seed preset implies 'coordinate'\)/],
    [{ textures: 'noise' }, /textures: unknown value "noise"; expected one of 'baked', 'filtered', 'procedural'/],
    [{ passes: 'two' }, /passes: unknown value "two"; expected one of 'auto', 'single'/],
    [{ antialias: 1 }, /antialias: expected true or false, got 1/],
    [{ reuse: 'no' }, /reuse: expected true or false, got no/],
    [{ frameBudget: 0 }, /frameBudget: must lie in \(0, 10000\)/],
    [{ frameBudget: '30' }, /frameBudget: expected a finite number/],
  ])('reject %j', (partial, message) => {
    expect(() => check(partial)).toThrow(message);
  });

  it('resolve a named motion into the velocity the shader gets, and compile it only when the camera moves', () => {
    const fall = resolveScene({ camera: { position: [0, 0, 4], motion: 'fall' } });
    expect(fall.moving).toBe(true);
    expect(fall.velocity[2]).toBeCloseTo(-0.5, 15);
    expect(resolveScene({ camera: { position: [0, 0, 4], motion: 'static' } }).moving).toBe(false);
    expect(resolveScene({}).velocity).toEqual([0, 0, 0]);
    // The orbit's velocity follows the camera as it moves along it.
    const orbit = resolveScene({ camera: { position: [0, 0, 10], motion: 'orbit' } });
    const later = resolveScene({ camera: { position: [10, 0, 0] } }, orbit.options);
    expect(later.velocity[0]).toBeCloseTo(0, 15);
    expect(later.velocity[2]).toBeCloseTo(-Math.sqrt(0.5 / 9), 15);
  });

  it('merge partial updates one level deep', () => {
    const merged = mergeOptions(DEFAULT_OPTIONS, { camera: { fov: 30 }, effects: { stars: false } });
    expect(merged.camera.fov).toBe(30);
    expect(merged.camera.position).toEqual(DEFAULT_OPTIONS.camera.position);
    expect(merged.effects.stars).toBe(false);
    expect(merged.effects.disk).toBe(true);
  });
});

describe('<black-hole-view> attributes', () => {
  const element = (attrs) => ({ getAttribute: (n) => attrs[n] ?? null, hasAttribute: (n) => n in attrs });

  it('parse effect lists relative to the defaults', () => {
    expect(parseEffects('none stars')).toMatchObject({ stars: true, disk: false, doppler: false });
    expect(parseEffects('-doppler, -beaming')).toMatchObject({ doppler: false, beaming: false, disk: true });
    expect(() => parseEffects('stars sparkles')).toThrow(/unknown effect "sparkles"/);
  });

  it('parse numbers and report the attribute that does not', () => {
    expect(parseAttributes(element({ distance: '12', fov: '30' }))).toMatchObject({ view: { distance: 12 }, options: { camera: { fov: 30 } } });
    expect(() => parseAttributes(element({ distance: 'far' }))).toThrow(/<black-hole-view distance="far">: expected a number/);
    expect(() => parseAttributes(element({ exposure: '' }))).toThrow(/exposure=""/);
  });

  it('take every absent attribute\'s value from the table, and those are valid options (with a spin too)', () => {
    for (const row of ATTRIBUTE_TABLE) {
      const expected = row.type === 'boolean' ? false : row.attribute === 'effects' ? parseEffects('') : row.default;
      expect(readAttribute(element({}), row.attribute), row.attribute).toEqual(expected);
    }
    const { options } = parseAttributes(element({}));
    expect(options.camera.model).toBe(ATTRIBUTE_TABLE.find((r) => r.attribute === 'camera-model').default);
    expect(() => check(options)).not.toThrow();
    expect(() => check(parseAttributes(element({ spin: '0.9' })).options)).not.toThrow();
    expect(() => readAttribute(element({}), 'colour')).toThrow(/no attribute "colour"/);
  });

  it('give the frame budget in ms, 30 unless told, 0 for whole frames, and antialias by presence', () => {
    expect(parseAttributes(element({})).options).toMatchObject({ frameBudget: 30, antialias: false });
    expect(parseAttributes(element({ 'frame-budget': '12.5', antialias: '' })).options).toMatchObject({ frameBudget: 12.5, antialias: true });
    expect(parseAttributes(element({ 'frame-budget': '0' })).options.frameBudget).toBe(null);
    expect(() => parseAttributes(element({ 'frame-budget': '-5' }))).toThrow(/frame-budget="-5">: expected milliseconds ≥ 0/);
    // Every attribute's options are valid renderer options.
    expect(() => check(parseAttributes(element({ 'frame-budget': '12.5', antialias: '' })).options)).not.toThrow();
  });
});
