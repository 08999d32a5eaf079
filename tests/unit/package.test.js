// The package's contracts that need no browser: package.json's entry points
// and files, custom-elements.json equal to what the element's tables make,
// the README documenting every attribute, property and event, and the
// attribute defaults agreeing with the renderer's defaults.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { ATTRIBUTE_TABLE, ELEMENT_EVENTS, VIEW_ATTRIBUTES, parseAttributes } from '../../src/gl/element/attributes.js';
import { DEFAULT_OPTIONS } from '../../src/physics/scene.js';
import { CAMERA_DEFAULTS } from '../../src/physics/camera.js';
import { ORBIT_DEFAULTS, clampOrbit, nearestDistance, orbitPosition } from '../../src/physics/orbit.js';
import { manifestText } from '../../scripts/manifest.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const read = (file) => fs.readFileSync(path.join(ROOT, file), 'utf8');
const pkg = JSON.parse(read('package.json'));

describe('package.json', () => {
  it('has an exports map with a types condition for each entry, and files that hold them', () => {
    expect(Object.keys(pkg.exports).sort()).toEqual(['.', './package.json', './physics', './shaders']);
    for (const [entry, target] of Object.entries(pkg.exports)) {
      if (entry === './package.json') continue;
      expect(Object.keys(target), entry).toEqual(['types', 'default']); // "types" first, as TypeScript requires
      expect(fs.existsSync(path.join(ROOT, target.types)), target.types).toBe(true);
      expect(pkg.files.some((f) => target.default.startsWith(`./${f}`)), target.default).toBe(true);
      expect(pkg.files.some((f) => target.types.startsWith(`./${f}`)), target.types).toBe(true);
    }
    expect(pkg.types).toBe(pkg.exports['.'].types);
    expect(pkg.sideEffects).toContain(pkg.exports['.'].default); // the entry that defines the element
    expect(pkg.sideEffects).not.toContain(pkg.exports['./physics'].default);
    expect(pkg.customElements).toBe('custom-elements.json');
  });

  it('builds before packing and depends on nothing at run time', () => {
    expect(pkg.scripts.prepack).toMatch(/npm run build:lib/);
    for (const mode of ['lib', 'lib-physics', 'lib-shaders']) expect(pkg.scripts['build:lib']).toContain(`--mode ${mode} `.trimEnd());
    expect(pkg.dependencies ?? {}).toEqual({});
    expect(fs.existsSync(path.join(ROOT, 'LICENSE'))).toBe(true);
    expect(read('CHANGELOG.md')).toContain(`## ${pkg.version}`);
  });

  it('is installed by the name the README gives', () => {
    expect(read('README.md')).toContain(`npm install ${pkg.name}`);
  });
});

describe('custom-elements.json and the README', () => {
  it('the committed manifest is the one the element’s tables make (npm run manifest)', () => {
    expect(read('custom-elements.json')).toBe(manifestText());
  });

  it('the README documents every attribute, property and event', () => {
    const readme = read('README.md');
    for (const a of ATTRIBUTE_TABLE) {
      expect(readme, a.attribute).toContain(`\`${a.attribute}\``);
      expect(readme, a.property).toContain(`\`${a.property}\``);
    }
    for (const e of ELEMENT_EVENTS) expect(readme, e.name).toContain(`\`${e.name}\``);
    expect(readme).toContain('`toBlob(');
  });
});

describe('the element’s attribute table', () => {
  const none = { getAttribute: () => null, hasAttribute: () => false };

  it('gives the renderer’s defaults when no attribute is set', () => {
    const { view, options } = parseAttributes(none);
    expect(view).toEqual({ ...ORBIT_DEFAULTS });
    expect(orbitPosition(view.distance, view.inclination, view.azimuth)).toEqual([...CAMERA_DEFAULTS.position]);
    expect(options.camera.fov).toBe(DEFAULT_OPTIONS.camera.fov);
    expect(options).toMatchObject({ quality: DEFAULT_OPTIONS.quality, exposure: DEFAULT_OPTIONS.exposure, output: DEFAULT_OPTIONS.output, time: null, pixelRatio: null });
    expect(options.effects).toEqual({ ...DEFAULT_OPTIONS.effects });
    expect(options.disk.outer).toBe(DEFAULT_OPTIONS.disk.outer);
    const byName = Object.fromEntries(ATTRIBUTE_TABLE.map((a) => [a.attribute, a.default]));
    expect(byName).toMatchObject({ distance: view.distance, inclination: view.inclination, azimuth: view.azimuth, fov: options.camera.fov, quality: options.quality, exposure: options.exposure, 'disk-outer': options.disk.outer });
  });

  it('names every property in camelCase and observes every renderer attribute', () => {
    for (const a of ATTRIBUTE_TABLE) expect(a.property).toBe(a.attribute.replace(/-([a-z])/g, (_, c) => c.toUpperCase()));
    expect(VIEW_ATTRIBUTES).toEqual(['distance', 'inclination', 'azimuth', 'fov', 'quality', 'motion', 'camera-model', 'spin', 'effects', 'exposure', 'time', 'disk-outer', 'output', 'pixel-ratio', 'frame-budget', 'memory-budget', 'antialias', 'sky-stars', 'sky-galaxy', 'sky-orientation']);
    expect(() => parseAttributes({ getAttribute: (n) => (n === 'controls' ? 'lazy' : null), hasAttribute: (n) => n === 'controls' })).toThrow(/controls="lazy"/);
  });

  it('clamps an orbit to its limits', () => {
    expect(clampOrbit({ distance: 0.5, inclination: -10, azimuth: 725 })).toEqual({ distance: 1.05, inclination: 0.5, azimuth: 5 });
    expect(clampOrbit({ distance: 1e9, inclination: 200, azimuth: -30 })).toEqual({ distance: 1e4, inclination: 179.5, azimuth: -30 });
    // The falling camera, which goes on inside the horizon, keeps a place there, down to the end of its fall.
    expect(clampOrbit({ distance: 0.5, inclination: 80, azimuth: 10 }, nearestDistance('fall'))).toEqual({ distance: 0.5, inclination: 80, azimuth: 10 });
    expect(clampOrbit({ distance: 0.01, inclination: 80, azimuth: 10 }, nearestDistance('fall')).distance).toBe(0.05);
    expect(nearestDistance('orbit')).toBe(1.05);
  });
});

describe('the type declarations', () => {
  // Every name an entry point exports is declared in its .d.ts (and nothing declared is missing from it).
  const declared = (file) => new Set([...read(file).matchAll(/^export (?:declare )?(?:const|function|class|let) (\w+)/gm)].map((m) => m[1]));
  it.each([
    ['src/index.js', 'types/index.d.ts'],
    ['src/physics/index.js', 'types/physics.d.ts'],
    ['src/shaders.js', 'types/shaders.d.ts'],
  ])('%s matches %s', async (entry, types) => {
    const exported = Object.keys(await import(`../../${entry}`));
    expect([...declared(types)].sort()).toEqual(exported.sort());
  });
});
