// The shader's assembly: the include resolver, the generated define header,
// and the twin rule (each GLSL function of the physics has its JS twin).
import { describe, expect, it } from 'vitest';
import { buildDefines, effectDefine, glslFloat } from '../../src/gl/program/defines.js';
import { stepUniforms } from '../../src/gl/frame/uniforms.js';
import { EFFECT_DEFAULTS, EFFECT_NAMES } from '../../src/physics/scene.js';
import { SHADER_FILES, fragmentSource, resolveIncludes } from '../../src/gl/program/shaderSource.js';
import { numberedExcerpt, ShaderCompileError } from '../../src/gl/program/program.js';
import * as physics from '../../src/physics/index.js';

const scene = (over = {}) => ({
  quality: physics.resolveQuality('seed'),
  cameraModel: 'coordinate',
  effects: { ...EFFECT_DEFAULTS },
  output: 'color',
  ...over,
});

describe('include resolver', () => {
  it('pastes each included file once and fails loudly on an unknown name', () => {
    const sources = { 'a.glsl': '#include "b.glsl"\n#include "b.glsl"\nA', 'b.glsl': 'B' };
    const out = resolveIncludes('a.glsl', sources);
    expect(out.match(/^B$/gm)).toHaveLength(1);
    expect(() => resolveIncludes('a.glsl', { 'a.glsl': '#include "nope.glsl"' })).toThrow(/no file "nope.glsl"/);
  });

  it('leaves no #include in the assembled program and starts with #version', () => {
    const src = fragmentSource(buildDefines(scene()).header);
    expect(src.startsWith('#version 300 es\n')).toBe(true);
    expect(src).not.toMatch(/#include/);
  });
});

describe('define header', () => {
  it('takes every physical constant from src/physics/constants.js', () => {
    const { header } = buildDefines(scene());
    for (const name of ['R_HORIZON', 'R_PHOTON', 'B_CRIT', 'R_ISCO', 'ESCAPE_RADIUS', 'MASS']) {
      expect(header).toContain(`#define ${name} ${glslFloat(physics[name])}\n`);
    }
    // …and the shader files restate none of them.
    for (const [file, text] of Object.entries(SHADER_FILES)) {
      expect(text, file).not.toMatch(/#define\s+(R_HORIZON|R_PHOTON|B_CRIT|R_ISCO|ESCAPE_RADIUS|MASS)\b/);
      expect(text, file).not.toMatch(/2\.598|\b40\.0\b/);
    }
  });

  it('gives the seed preset’s step rule exactly, as uniforms: no number of a step rule is in a header', () => {
    const { header } = buildDefines(scene());
    expect(stepUniforms(physics.resolveQuality('seed'))).toEqual({ uStepFactor: 0.12, uMaxSteps: 380, uMinStep: 0.02, uMaxStep: 0.7, uDiskStep: 0.085 });
    expect(header).not.toContain('METHOD_PLANE');
    expect(header).not.toMatch(/STEP|U_FLOOR/);
    expect(stepUniforms(physics.resolveQuality('high'))).toEqual({ uStepFactor: 0.08, uMaxSteps: 800, uStepFloor: 0.05 });
  });

  it('compiles one program for every preset of the plane march: their step rules differ only in uniforms', () => {
    const headers = ['draft', 'default', 'high', 'reference'].map((quality) => buildDefines(scene({ quality: physics.resolveQuality(quality) })).header);
    expect(new Set(headers).size).toBe(1);
    expect(headers[0]).toContain('#define METHOD_PLANE\n');
    // …and each uniform the header's march reads is declared: the names stepUniforms gives.
    const uniforms = SHADER_FILES['uniforms.glsl'];
    for (const name of [...Object.keys(stepUniforms(physics.resolveQuality('default'))), ...Object.keys(stepUniforms(physics.resolveQuality('seed')))]) expect(uniforms).toMatch(new RegExp(`uniform (float|int) ${name};`));
  });

  it.each(EFFECT_NAMES)('switching %s changes the header and the program key', (name) => {
    const moving = name === 'skyShift'; // the sky's shift exists only for a moving camera
    const on = buildDefines(scene({ moving }));
    const off = buildDefines(scene({ moving, effects: { ...EFFECT_DEFAULTS, [name]: false } }));
    expect(on.header).toContain(`#define ${effectDefine(name)}\n`);
    expect(off.header).not.toContain(`#define ${effectDefine(name)}\n`);
    expect(off.key).not.toBe(on.key);
  });

  it('names the camera model and the output', () => {
    expect(buildDefines(scene({ cameraModel: 'static' })).header).toContain('#define CAMERA_STATIC');
    expect(buildDefines(scene()).header).not.toContain('CAMERA_STATIC');
    expect(buildDefines(scene({ output: 'fate' })).header).toContain('#define OUTPUT_FATE');
  });

  it('writes GLSL float literals', () => {
    expect(glslFloat(1)).toBe('1.0');
    expect(glslFloat(0.085)).toBe('0.085');
    expect(glslFloat(1e-7)).toBe('1e-7');
    expect(() => glslFloat(NaN)).toThrow();
  });
});

describe('the GLSL twin', () => {
  // File for file and function for function: each GLSL file of the physics, its JS twin module, and
  // the functions defined under the same name in both (13 files; the Kerr march's disk redshift is
  // diskRedshift in redshift.glsl under KERR, kerrDiskRedshift in kerrMarch.js).
  const TWINS = {
    'integrator.glsl': ['integrator.js', ['accel', 'insideDiskSlab', 'stepSize', 'distanceToSphere', 'enterSphere', 'exactFate']],
    'verlet.glsl': ['integrator.js', ['marchVerlet']],
    'plane.glsl': ['plane.js', ['rk4Step', 'planeStep', 'firstCrossing', 'skyAt', 'insideSweep', 'marchPlane']],
    'rain.glsl': ['rain.js', ['rainRay']],
    'straight.glsl': ['straight.js', ['marchStraight']],
    'camera.glsl': ['camera.js', ['localToCoordinate', 'coordinateToLocal', 'cameraRay']],
    'redshift.glsl': ['redshift.js', ['orbitalSpeed', 'diskRedshift']],
    'color.glsl': ['color.js', ['planckChromaticity', 'acesTonemap', 'srgbEncode']],
    'encode.glsl': ['encode.js', ['encodeShift', 'encodeDirection']],
    'motion.glsl': ['motion.js', ['aberrateToStatic', 'observerShift']],
    'kerr.glsl': ['kerrMarch.js', ['kerrRates', 'kerrDragRate', 'kerrRk4', 'kerrStep', 'kerrLand', 'turnAboutAxis', 'kerrCrossingDirection', 'marchKerr']],
    'kerrCamera.glsl': ['kerrMarch.js', ['kerrPhoton']],
    'trace.glsl': ['trace.js', ['tracePixel']],
  };
  const JS = import.meta.glob('../../src/physics/*.js', { eager: true });
  const JS_TEXT = import.meta.glob('../../src/physics/*.js', { eager: true, query: '?raw', import: 'default' });
  const RETURN_TYPES = '(?:float|int|bool|vec2|vec3|vec4|uvec3|ivec3|March|KerrRay|KerrPhoton|void)';
  const cases = Object.entries(TWINS).flatMap(([file, [js, names]]) => names.map((name) => [name, file, js]));

  it.each(cases)('%s is defined in %s and exported by src/physics/%s', (name, file, js) => {
    expect(SHADER_FILES[file]).toMatch(new RegExp(`^${RETURN_TYPES}\\s+${name}\\s*\\(`, 'm'));
    expect(typeof JS[`../../src/physics/${js}`][name], `${js} exports ${name}`).toBe('function');
  });

  it('each twin file points at the other', () => {
    for (const [file, [js]] of Object.entries(TWINS)) {
      expect(SHADER_FILES[file], file).toContain(`src/physics/${js}`);
      expect(JS_TEXT[`../../src/physics/${js}`], js).toContain(file);
    }
  });

  it('each twin file opens with the same interface block: what goes in, what comes out, and its twin', () => {
    const block = /^\/\/ in: {3}\S.*\n\/\/ out: {2}\S.*\n\/\/ twin: (.+)\n/;
    for (const [file, [js]] of Object.entries(TWINS)) {
      expect(SHADER_FILES[file], file).toMatch(block);
      expect(SHADER_FILES[file].match(block)[1], file).toContain(`src/physics/${js}`);
      expect(JS_TEXT[`../../src/physics/${js}`], js).toMatch(block);
      expect(JS_TEXT[`../../src/physics/${js}`].match(block)[1], js).toContain(`shaders/${file}`);
    }
  });

  it('every function of the physics’ GLSL files is a twin, or named here as the shader’s own', () => {
    // Functions with no CPU twin: the shader's own texture, sky, disk light and shading.
    // The Kerr march's vector helpers (its JS twin does the same on arrays inline).
    // The broken-ray check (a NaN is a bug, drawn in an impossible colour).
    const SHADER_ONLY = new Set(['crossesAnnulus', 'kerrRadialRate', 'kerrAdd', 'brokenMarch']);
    for (const [file, [, names]] of Object.entries(TWINS)) {
      const defined = [...SHADER_FILES[file].matchAll(new RegExp(`^${RETURN_TYPES}\\s+(\\w+)\\s*\\(`, 'gm'))].map((m) => m[1]);
      for (const name of defined) expect(names.includes(name) || SHADER_ONLY.has(name), `${file}: ${name}`).toBe(true);
    }
  });
});

describe('compile errors', () => {
  it('quote the offending lines, numbered', () => {
    const source = ['a', 'b', 'c', 'd', 'e', 'f', 'g'].join('\n');
    const excerpt = numberedExcerpt("ERROR: 0:4: 'x' : undeclared identifier", source);
    expect(excerpt).toBe(' 2| b\n 3| c\n>4| d\n 5| e\n 6| f');
    const error = new ShaderCompileError('fragment shader compile', "ERROR: 0:4: 'x'", source);
    expect(error.message).toMatch(/fragment shader compile failed/);
    expect(error.message).toContain('>4| d');
  });
});
