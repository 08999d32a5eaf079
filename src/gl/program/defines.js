// The define header that specialises the fragment shader to one scene: the
// physical constants of src/physics/ (defined there once), the quality
// preset's march (its step rule's numbers are uniforms), the camera model, the output and one EFFECT_* define per
// switched-on effect. Code for a switched-off effect is removed by the
// preprocessor, not skipped at run time. The header is also the program's cache key.

import { B_CRIT, DISK_NOISE_OCTAVES, DISK_RING_CELLS, DISK_STREAK_CELLS, ESCAPE_RADIUS, MASS, R_HORIZON, R_ISCO, R_PHOTON, SHEAR_PERIOD } from '../../physics/constants.js';
import { PLANCK_T_MAX, PLANCK_T_MIN } from '../../physics/color.js';
import { EFFECT_NAMES } from '../../physics/scene.js';
import { POINT_SPREAD_PEAK, POINT_SPREAD_REACH, POINT_SPREAD_SIGMA } from '../../physics/footprint.js';
import { STAR_CELLS, STAR_CELL_ROWS, STAR_MARGIN, STAR_ROW_HEIGHT, STAR_TEXTURE_SHIFT, STAR_TEXTURE_WIDTH } from '../../physics/starIndex.js';
import { STAR_DENSITY_SCALE } from '../../sky/starDensity.js';
import { TABLE_BETA, TABLE_COLUMNS, TABLE_GUARD, TABLE_RADIAL, TABLE_ROWS } from '../../physics/rayTable.js';

/** A JS number as a GLSL float literal (always with a decimal point or exponent). */
export function glslFloat(x) {
  if (!Number.isFinite(x)) throw new RangeError(`glslFloat: ${x} has no GLSL literal`);
  const s = String(x);
  return /[.e]/.test(s) ? s : `${s}.0`;
}

/** effects.gravitationalRedshift → EFFECT_GRAVITATIONAL_REDSHIFT */
export const effectDefine = (name) => `EFFECT_${name.replace(/[A-Z]/g, (c) => `_${c}`).toUpperCase()}`;

const PHYSICS = { R_HORIZON, MASS, R_PHOTON, B_CRIT, R_ISCO, ESCAPE_RADIUS, SHEAR_PERIOD, PLANCK_T_MIN, PLANCK_T_MAX, DISK_STREAK_CELLS, DISK_RING_CELLS, STAR_CELLS, STAR_MARGIN, STAR_ROW_HEIGHT, POINT_SPREAD_SIGMA, POINT_SPREAD_REACH, POINT_SPREAD_PEAK, STAR_DENSITY_SCALE };

/** The #define lines of the constants of src/physics/ that GLSL reads (every program's, the bake's too). */
export function constantDefines() {
  const lines = Object.entries(PHYSICS).map(([name, value]) => `#define ${name} ${glslFloat(value)}`);
  lines.push(`#define DISK_NOISE_OCTAVES ${DISK_NOISE_OCTAVES}`, `#define STAR_TEXTURE_WIDTH ${STAR_TEXTURE_WIDTH}`, `#define STAR_TEXTURE_SHIFT ${STAR_TEXTURE_SHIFT}`, `#define STAR_CELL_ROWS ${STAR_CELL_ROWS}`);
  return `${lines.join('\n')}\n`;
}

/** Every program's first lines, the one place they are written: version, precision, then the constants. */
export const preamble = () => `#version 300 es\nprecision highp float;\nprecision highp int;\n${constantDefines()}`;

/**
 * Rays per edge pixel with antialiasing, on the rank-1 lattice of a Fibonacci
 * number and its predecessor (shaders/main.frag, PASS_RAYS): 13 distinct rows
 * and columns, so an image 0.1 pixel thin is met by one ray or two in every pixel.
 */
export const ANTIALIAS_RAYS = 13;
export const ANTIALIAS_GENERATOR = 8;

/**
 * textures 'baked' and 'filtered': the disk's noise and the procedural
 * galactic band's are fetched from textures baked once
 * (src/gl/textures/diskTexture.js, galaxyTexture.js); the geometry pass reads
 * neither (it is given 'procedural'). 'filtered' gives the disk's texture mip
 * levels where the context renders to float (DISK_TEXTURE_MIPMAPPED).
 */
/**
 * { quality (resolved step rule), cameraModel, kerr, effects, output, moving, … } → { header, key }.
 * `table`: a geometry pass that reads the camera radius's ray table (where the scene's rays have one).
 * `key` is a short readable summary for stats; `header` identifies the program.
 */
export function buildDefines({ quality, cameraModel, kerr = false, effects, output, moving = false, rain = false, textures = 'baked', pass = 'single', antialias = false, raysBlock = 4, galaxy = 'catalog', turned = false, scaled = false, floatTargets = false, table = false }) {
  const lines = [preamble().trimEnd()];
  // The step rule's numbers are uniforms (stepUniforms, frame/uniforms.js): presets of one method share a program.
  if (quality.method === 'plane') lines.push('#define METHOD_PLANE');
  if (quality.fateGuard) lines.push('#define FATE_GUARD');
  if (cameraModel === 'static') lines.push('#define CAMERA_STATIC');
  if (kerr) lines.push('#define KERR'); // the Kerr march, shaders/kerr.glsl: a spinning hole's (the scene's kerr constants)
  if (moving) lines.push('#define CAMERA_MOVING');
  if (moving && rain) lines.push('#define CAMERA_RAIN'); // the 'fall' camera's own frame, regular through the horizon (rain.glsl)
  if (output !== 'color') lines.push(`#define OUTPUT_${output.toUpperCase()}`);
  // The sky's shift exists only for a moving camera: at rest nothing of it is compiled, and the key says so.
  const on = EFFECT_NAMES.filter((name) => effects[name] && (name !== 'skyShift' || moving));
  for (const name of on) lines.push(`#define ${effectDefine(name)}`);
  const baked = textures !== 'procedural';
  if (effects.disk && baked) lines.push('#define DISK_TEXTURE_BAKED');
  // 'filtered', where the context renders to float: the disk's texture in RG16F with mip levels, read over the footprint.
  const diskMipmapped = effects.disk && textures === 'filtered' && floatTargets;
  if (diskMipmapped) lines.push('#define DISK_TEXTURE_MIPMAPPED');
  const catalogGalaxy = effects.galaxy && galaxy === 'catalog';
  if (catalogGalaxy) lines.push('#define GALAXY_CATALOG'); // the Milky Way's cube map (sky.glsl), not the procedural band
  if (effects.galaxy && baked && !catalogGalaxy) lines.push('#define GALAXY_TEXTURE_BAKED');
  if (pass !== 'geometry' && pass !== 'single' && turned) lines.push('#define GEOMETRY_TURNED'); // it reads the geometry turned: turn.glsl
  const shading = pass !== 'geometry' && pass !== 'single';
  if (shading && scaled) lines.push('#define GEOMETRY_SCALED'); // it reads the stored rays at a reduced internal scale: gbuffer.glsl
  if (pass === 'geometry') lines.push('#define PASS_GEOMETRY');
  // The geometry pass takes its rays from the camera radius's table (rayTable.glsl); which scenes have one is tableScene's (split.js).
  const tabled = table && pass === 'geometry';
  if (tabled) {
    lines.push('#define GEOMETRY_TABLE', `#define TABLE_ROWS ${TABLE_ROWS}`, `#define TABLE_COLUMNS ${TABLE_COLUMNS}`);
    lines.push(`#define TABLE_BETA ${glslFloat(TABLE_BETA)}`, `#define TABLE_GUARD ${glslFloat(TABLE_GUARD)}`, `#define TABLE_RADIAL ${glslFloat(TABLE_RADIAL)}`);
  }
  if (pass === 'sky') lines.push('#define PASS_SKY');
  if (pass === 'shade') lines.push('#define PASS_SHADE');
  if (pass === 'rays') lines.push('#define PASS_RAYS', `#define RAYS_BLOCK ${raysBlock}`);
  if (pass === 'rays' && antialias) lines.push('#define ANTIALIAS', `#define ANTIALIAS_RAYS ${ANTIALIAS_RAYS}`, `#define ANTIALIAS_GENERATOR ${ANTIALIAS_GENERATOR}`);
  const header = `${lines.join('\n')}\n`;
  const procedural = textures === 'procedural' && pass !== 'geometry';
  const key = `${quality.name}/${cameraModel}${moving ? (rain ? '+rain' : '+moving') : ''}/${output}/${on.join('+') || 'none'}${procedural ? '/procedural' : ''}${diskMipmapped ? '/filtered' : ''}${pass === 'single' ? '' : `/${pass}`}${pass === 'rays' && antialias ? '+aa' : ''}${turned && pass !== 'geometry' ? '+turned' : ''}${scaled && shading ? '+scaled' : ''}${tabled ? '+table' : ''}`;
  return { header, key };
}

/** The defines of a resolved scene (resolveScene in src/physics/scene.js) drawn in one pass; `floatTargets`: the context renders to float. */
export const sceneDefines = (scene, floatTargets = false) =>
  buildDefines({ quality: scene.quality, cameraModel: scene.cameraModel, kerr: scene.kerr !== null, effects: scene.options.effects, output: scene.options.output, moving: scene.moving, rain: scene.rain, textures: scene.options.textures, galaxy: scene.sky.galaxy, floatTargets });
