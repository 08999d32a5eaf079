// The split frame's decisions, in Node: which scenes split and why not, which
// switches the geometry pass depends on (so that the others re-shade only),
// and the baked disk texture's size.

import { describe, expect, it } from 'vitest';
import { resolveScene } from '../../src/physics/scene.js';
import { GEOMETRY_EFFECTS, SKY_EFFECTS, singlePassReason, splitDefines } from '../../src/gl/frame/split.js';
import { DISK_TEXELS_PER_CELL, diskTextureSize } from '../../src/gl/textures/diskTexture.js';
import { DISK_NOISE_OCTAVES, DISK_RING_CELLS, DISK_STREAK_CELLS } from '../../src/physics/constants.js';
import { EFFECT_NAMES } from '../../src/physics/scene.js';
import { sceneDefines } from '../../src/gl/program/defines.js';

const CAN = { floatTargets: true, drawBuffers: 8, raysBlock: 2 };

describe('which frames split', () => {
  it.each([
    [{}, CAN, null],
    [{ effects: { lensing: false } }, CAN, null],
    [{ quality: 'seed' }, CAN, "the seed preset's Verlet march"],
    [{ quality: { method: 'verlet', stepFactor: 0.1, minStep: 0.01, maxStep: 1, diskStep: 0.05, maxSteps: 200 } }, CAN, 'Verlet march'],
    [{ quality: 'seed', effects: { lensing: false } }, CAN, null], // straight rays: no Verlet march at all
    [{ output: 'fate' }, CAN, "output 'fate'"],
    [{ passes: 'single' }, CAN, "passes: 'single'"],
    [{}, { ...CAN, floatTargets: false }, 'no EXT_color_buffer_float'],
    [{}, { ...CAN, drawBuffers: 2 }, '2 draw buffers'],
  ])('%j (%j) → %s', (options, capabilities, reason) => {
    const got = singlePassReason(resolveScene(options), capabilities);
    if (reason === null) expect(got).toBe(null);
    else expect(got).toContain(reason);
  });
});

describe('the split programs', () => {
  const headers = (options) => splitDefines(resolveScene(options));

  it('share the geometry program across every switch that acts in shading alone', () => {
    const base = headers({});
    for (const name of EFFECT_NAMES) {
      const other = headers({ effects: { [name]: false } });
      const expected = GEOMETRY_EFFECTS.includes(name);
      expect(other.geometry.header !== base.geometry.header, name).toBe(expected);
      expect(other.shade.header !== base.shade.header || name === 'skyShift', name).toBe(true);
    }
    // Exposure, time, the disk's temperature and thickness are uniforms: the same three programs.
    expect(headers({ exposure: 3, time: 2, disk: { temperature: 9000, halfThickness: 0.3 } })).toEqual(base);
  });

  it('look the sky up in a pass of its own, which no switch of the march or the shading alone changes', () => {
    const base = headers({});
    for (const name of EFFECT_NAMES) {
      const other = headers({ effects: { [name]: false } });
      expect(other.sky.header !== base.sky.header, name).toBe(SKY_EFFECTS.includes(name));
    }
    expect(headers({ sky: { galaxy: 'procedural' } }).sky.header).not.toBe(base.sky.header);
    expect(headers({ sky: { stars: 'procedural', orientation: 'equatorial' } }).sky).toEqual(base.sky); // the stars are textures, the orientation a uniform
  });

  it('put the sky’s shift in the sky pass for a moving camera, never in the geometry pass', () => {
    const moving = { camera: { position: [0, 2, 10], motion: 'fall' } };
    for (const name of ['skyShift', 'doppler', 'beaming', 'gravitationalRedshift']) {
      expect(headers({ ...moving, effects: { [name]: false } }).sky.header, name).not.toBe(headers(moving).sky.header);
    }
    expect(headers({ ...moving, effects: { skyShift: false } }).geometry.header).toBe(headers(moving).geometry.header);
  });

  it('draw a turned camera with programs of their own, reading the directions the geometry pass stores for every frame', () => {
    const turns = splitDefines(resolveScene({}));
    expect(turns.geometry.header).not.toContain('GEOMETRY_TURN');
    for (const [name, key] of [['skyTurned', 'sky'], ['shadeTurned', 'shade'], ['raysTurned', 'rays']]) {
      expect(turns[name].header).toContain('#define GEOMETRY_TURNED');
      expect(turns[name].header.replace('#define GEOMETRY_TURNED\n', '')).toBe(turns[key].header);
      expect(turns[name].key).toBe(`${turns[key].key}+turned`);
    }
  });

  it('read the disk’s texture over each pixel’s footprint only with textures: \'filtered\', in the passes that shade', () => {
    const base = headers({});
    const filtered = headers({ textures: 'filtered' });
    expect(filtered.geometry.header).toBe(base.geometry.header);
    expect(filtered.sky.header).toBe(base.sky.header); // the sky pass reads no disk
    for (const pass of ['shade', 'rays']) {
      expect(filtered[pass].header).toBe(base[pass].header.replace('#define DISK_TEXTURE_BAKED\n', '#define DISK_TEXTURE_BAKED\n#define DISK_TEXTURE_MIPMAPPED\n'));
      expect(filtered[pass].key).toMatch(/\/filtered/);
      expect(base[pass].header).not.toContain('DISK_TEXTURE_MIPMAPPED');
    }
    // No disk, nothing to filter.
    expect(headers({ textures: 'filtered', effects: { disk: false } }).shade).toEqual(headers({ effects: { disk: false } }).shade);
    // One pass: only where the context renders to float (its texture then has mip levels, read at the finest).
    const scene = resolveScene({ textures: 'filtered' });
    expect(sceneDefines(scene, false)).toEqual(sceneDefines(resolveScene({})));
    expect(sceneDefines(scene, true).header).toContain('#define DISK_TEXTURE_MIPMAPPED');
  });

  it('mark each pass, and antialiasing in the rays pass alone', () => {
    const aa = headers({ antialias: true });
    expect(aa.geometry.header).toContain('#define PASS_GEOMETRY');
    expect(aa.shade.header).toContain('#define PASS_SHADE');
    expect(aa.rays.header).toMatch(/#define PASS_RAYS\n#define RAYS_BLOCK \d+\n#define ANTIALIAS\n#define ANTIALIAS_RAYS 13\n#define ANTIALIAS_GENERATOR 8/);
    expect(aa.shade.header).toBe(headers({}).shade.header);
    expect(aa.geometry.header).not.toContain('DISK_TEXTURE_BAKED'); // the geometry pass reads no texture
  });
});

describe('the baked disk texture', () => {
  it('resolves the finest octave’s cells with DISK_TEXELS_PER_CELL texels each', () => {
    const finest = 2 ** (DISK_NOISE_OCTAVES - 1);
    const size = diskTextureSize({ inner: 3, outer: 12 });
    expect(size.width).toBe(DISK_STREAK_CELLS * finest * DISK_TEXELS_PER_CELL); // around the orbit: whole cells, so it wraps
    expect(size.height).toBe(Math.ceil(Math.log(4) * DISK_RING_CELLS * finest * DISK_TEXELS_PER_CELL));
    expect(size.lnInner).toBeCloseTo(Math.log(3), 15);
    expect(size.span).toBeCloseTo(Math.log(4), 15);
    // Never beyond what the GPU allows.
    expect(diskTextureSize({ inner: 1.01, outer: 40 }, 1024).height).toBe(1024);
  });
});
