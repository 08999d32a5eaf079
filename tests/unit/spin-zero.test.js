// spin: 0 (the default) compiles none of the Kerr code: for a spread of
// scenes, no pass of the program a hole at rest asks for defines KERR, and
// once the preprocessor has removed what is switched off, none of the Kerr
// march's functions, structs or uniforms is left in its source. With a spin
// the Kerr march is in, in every pass, and only then. That the Kerr march
// itself, run at spin 0, draws the Schwarzschild frame is
// tests/browser/spin-zero.test.js.

import { describe, expect, it } from 'vitest';
import { sceneDefines } from '../../src/gl/program/defines.js';
import { splitDefines } from '../../src/gl/frame/split.js';
import { SHADER_FILES, fragmentSource, raysVertexSource } from '../../src/gl/program/shaderSource.js';
import { resolveScene } from '../../src/physics/scene.js';
import { preprocess } from './preprocess.js';

const SCENES = {
  default: {},
  draft: { quality: 'draft' },
  high: { quality: 'high' },
  reference: { quality: 'reference' },
  seed: { quality: 'seed' },
  fate: { output: 'fate' },
  direction: { output: 'direction' },
  shift: { output: 'shift' },
  'no-disk': { effects: { disk: false } },
  straight: { effects: { lensing: false } },
  procedural: { textures: 'procedural' },
  antialias: { antialias: true },
  moving: { camera: { velocity: [0, 0, -0.3] } },
  'coordinate-camera': { camera: { model: 'coordinate' } },
};

/** Every name the Kerr files define: their functions, structs and the uniforms they read. */
const KERR_NAMES = [
  ...['kerr.glsl', 'kerrCamera.glsl'].flatMap((file) => [...SHADER_FILES[file].matchAll(/^(?:\w+)\s+(\w+)\s*\(|^struct\s+(\w+)/gm)].map((m) => m[1] ?? m[2])),
  ...[...SHADER_FILES['uniforms.glsl'].matchAll(/uniform\s+\w+\s+(uKerr\w+)/g)].map((m) => m[1]),
];

/** The preprocessed source without its comments: what the compiler parses. */
const parsed = (source) => preprocess(source).text.replace(/\/\/.*$/gm, '');

/** Every program a scene's frames compile, as the compiler sees it: the single pass, and the split's (the ray table's geometry pass among them). */
function programs(partial) {
  const scene = resolveScene(partial);
  const out = { single: sceneDefines(scene) };
  if (scene.quality.method === 'plane' && scene.options.output === 'color') Object.assign(out, splitDefines(scene));
  // A spinning hole has no ray table (split.js: table null).
  return Object.entries(out).filter(([, defines]) => defines !== null).map(([pass, { header }]) => ({
    pass,
    header,
    source: parsed(fragmentSource(header)) + (pass === 'rays' ? parsed(raysVertexSource(header)) : ''),
  }));
}

const kerrLeft = (source) => KERR_NAMES.filter((name) => new RegExp(`\\b${name}\\b`).test(source));

describe('spin 0 compiles no Kerr code', () => {
  it('knows the names to look for', () => {
    for (const name of ['marchKerr', 'kerrRk4', 'kerrPhoton', 'KerrRay', 'uKerrA']) expect(KERR_NAMES).toContain(name);
  });

  it.each(Object.keys(SCENES))('%s: no pass defines KERR or holds any of the Kerr march', (name) => {
    for (const { pass, header, source } of programs(SCENES[name])) {
      expect(header, pass).not.toMatch(/^#define KERR$/m);
      expect(kerrLeft(source), pass).toEqual([]);
    }
  });

  it.each(['default', 'draft', 'fate', 'shift', 'moving'])('%s with a spin: every pass holds the Kerr march', (name) => {
    for (const { pass, header, source } of programs({ ...SCENES[name], spin: 0.9 })) {
      expect(header, pass).toMatch(/^#define KERR$/m);
      expect(source, pass).toMatch(/\bmarchKerr\b|\bkerrPhoton\b/);
    }
  });
});
