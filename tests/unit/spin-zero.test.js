// spin: 0 (the default) compiles exactly the program it compiled before the
// spin option existed: for a spread of scenes, every pass's define header
// and its preprocessed source (comments and blank lines dropped, so only
// what the compiler parses counts) hash to the values recorded in
// tests/fixtures/spin0-programs.json, made at the commit before the Kerr
// shader code (44 programs). A deliberate change to the Schwarzschild
// shaders regenerates them: WRITE_SPIN0=1 npx vitest run tests/unit/spin-zero.test.js.
// With a spin, the KERR code is in, and only then.

import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { sceneDefines } from '../../src/gl/defines.js';
import { splitDefines } from '../../src/gl/split.js';
import { fragmentSource, raysVertexSource } from '../../src/gl/shaderSource.js';
import { resolveScene } from '../../src/physics/scene.js';
import { preprocess } from './preprocess.js';

const FIXTURE = new URL('../fixtures/spin0-programs.json', import.meta.url);

const parsed = (source) =>
  preprocess(source)
    .text.replace(/\/\/.*$/gm, '')
    .split('\n')
    .map((line) => line.trim().replace(/\s+/g, ' '))
    .filter(Boolean)
    .join('\n');
const hash = (text) => createHash('sha256').update(text).digest('hex').slice(0, 16);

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

/** Every program a scene's frames compile: the single pass, and the split's three. */
function programs(partial) {
  const scene = resolveScene(partial);
  const out = { single: sceneDefines(scene) };
  if (scene.quality.method === 'plane' && scene.options.output === 'color') Object.assign(out, splitDefines(scene));
  return Object.fromEntries(
    Object.entries(out).map(([pass, { header }]) => [
      pass,
      { header: hash(header), fragment: hash(parsed(fragmentSource(header))), ...(pass === 'rays' ? { vertex: hash(parsed(raysVertexSource(header))) } : {}) },
    ]),
  );
}

const current = Object.fromEntries(Object.entries(SCENES).map(([name, partial]) => [name, programs(partial)]));
if (process.env.WRITE_SPIN0) writeFileSync(FIXTURE, `${JSON.stringify(current, null, 1)}\n`);
const recorded = JSON.parse(readFileSync(FIXTURE, 'utf8'));

describe('spin 0 compiles today’s Schwarzschild program', () => {
  it.each(Object.keys(SCENES))('%s: every pass’s header and source unchanged', (name) => {
    expect(current[name]).toEqual(recorded[name]);
  });
});
