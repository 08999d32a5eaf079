// The split frame (shaders/gbuffer.glsl, shade.glsl): a geometry pass that
// marches every pixel's ray into four RGBA32F render targets, a sky pass that
// finds the sky's light behind each escaped ray from its direction and its
// neighbours' (its footprint: shaders/footprint.glsl) into a fifth, and a
// shading pass that colours them. While the camera, the size, the preset and
// the geometry's options stay, a new frame (the disk turning, a new exposure)
// is the shading pass alone. Here: which scenes and browsers can split, the
// programs' defines, and the render targets.

import { buildDefines } from '../program/defines.js';

/** Render targets of the geometry pass; GBUFFER_CROSSINGS = this − 1 disk crossings each. */
export const GEOMETRY_TARGETS = 4;
/** Pixels across a block of the rays pass (one point each), where the GPU draws points that large. */
export const RAYS_BLOCK = 2;

/**
 * The effects the geometry pass depends on (the march); the sky pass's are
 * the sky's, and for a moving camera its shift, which obeys three more
 * switches; every other switch acts in the shading pass alone.
 */
export const GEOMETRY_EFFECTS = Object.freeze(['lensing', 'disk']);
export const SKY_EFFECTS = Object.freeze(['stars', 'galaxy']);
export const MOVING_SKY_EFFECTS = Object.freeze(['skyShift', 'doppler', 'beaming', 'gravitationalRedshift']);

/**
 * Why a scene draws in one pass (a string), or null when it can split:
 * the Verlet presets keep their volumetric march, the 'fate', 'direction' and
 * 'shift' outputs are one cheap pass already, and the browser must render to
 * float targets with enough draw buffers.
 */
export function singlePassReason(scene, capabilities) {
  const { options, quality } = scene;
  if (options.passes === 'single') return "passes: 'single'";
  if (options.output !== 'color') return `output '${options.output}'`;
  if (quality.method !== 'plane' && options.effects.lensing) return `the ${quality.name} preset's Verlet march`;
  if (!capabilities.floatTargets) return 'no EXT_color_buffer_float';
  if (capabilities.drawBuffers < GEOMETRY_TARGETS) return `${capabilities.drawBuffers} draw buffers`;
  return null;
}

/**
 * Whether a scene's dragged frames may take their rays from the camera
 * radius's ray table (src/physics/rayTable.js): a Schwarzschild hole, a plane
 * preset, lensing on, and the reuse option on.
 */
export const tableScene = (scene) => scene.kerr === null && scene.quality.method === 'plane' && scene.options.effects.lensing && scene.options.reuse;

/**
 * The defines of the split's four programs: { geometry, sky, shade, rays },
 * each { header, key }, three more, { skyTurned, shadeTurned, raysTurned },
 * that draw a camera turned about the spin axis from the stored rays (compiled
 * when a camera first turns), `table`, the geometry pass that reads the ray
 * table (null where tableScene says no; compiled when a camera first moves
 * otherwise), and variant({ turned, scaled }): the sky, shade
 * and rays programs that read the stored rays turned, or stored at a reduced
 * internal scale (a memory budget), or both.
 */
export function splitDefines(scene, raysBlock = RAYS_BLOCK) {
  const base = { quality: scene.quality, cameraModel: scene.cameraModel, kerr: scene.kerr !== null, output: 'color', moving: scene.moving, rain: scene.rain, galaxy: scene.sky.galaxy, floatTargets: true };
  const effects = scene.options.effects;
  const only = (test) => Object.fromEntries(Object.keys(effects).map((name) => [name, test(name) && effects[name]]));
  const geometryEffects = only((name) => GEOMETRY_EFFECTS.includes(name));
  const skyEffects = only((name) => SKY_EFFECTS.includes(name) || (scene.moving && MOVING_SKY_EFFECTS.includes(name)));
  const textures = scene.options.textures;
  const antialias = scene.options.antialias;
  const variant = ({ turned = false, scaled = false } = {}) => ({
    sky: buildDefines({ ...base, effects: skyEffects, textures, pass: 'sky', turned, scaled }),
    shade: buildDefines({ ...base, effects, textures, pass: 'shade', turned, scaled }),
    rays: buildDefines({ ...base, effects, textures, pass: 'rays', antialias, raysBlock, turned, scaled }),
  });
  const geometry = buildDefines({ ...base, effects: geometryEffects, textures: 'procedural', pass: 'geometry' });
  const table = tableScene(scene) ? buildDefines({ ...base, effects: geometryEffects, textures: 'procedural', pass: 'geometry', table: true }) : null;
  const { sky, shade, rays } = variant();
  const turned = variant({ turned: true });
  // variant is no program of its own: kept out of the entries a caller lists.
  return Object.defineProperty({ geometry, sky, shade, rays, skyTurned: turned.sky, shadeTurned: turned.shade, raysTurned: turned.rays, table }, 'variant', { value: variant });
}

/** What the browser offers the split: { floatTargets, drawBuffers, raysBlock }. */
export function splitCapabilities(gl) {
  const floatTargets = Boolean(gl.getExtension('EXT_color_buffer_float'));
  const drawBuffers = Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS));
  const maxPoint = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE)[1];
  return { floatTargets, drawBuffers, raysBlock: maxPoint >= RAYS_BLOCK ? RAYS_BLOCK : 1 };
}

/** GPU memory a pixel of the geometry targets holds (four RGBA32F), and one of the sky's (RGBA16F, at the picture's size). */
export const GEOMETRY_PIXEL_BYTES = 16 * GEOMETRY_TARGETS;
export const SKY_PIXEL_BYTES = 8;

/** [width, height] of the geometry targets for a width × height picture at internal scale `scale`. */
export const geometrySize = (width, height, scale) =>
  (scale === 1 ? [width, height] : [Math.max(1, Math.round(width * scale)), Math.max(1, Math.round(height * scale))]);

/** GPU memory of the targets of a width × height picture at internal scale `scale`. */
export function geometryTargetBytes(width, height, scale = 1) {
  const [w, h] = geometrySize(width, height, scale);
  return w * h * GEOMETRY_PIXEL_BYTES + width * height * SKY_PIXEL_BYTES;
}

/**
 * The geometry targets (at the internal scale's size) and the sky's (at the
 * picture's), (re)allocated when either size changes.
 */
export function createGeometryTargets(gl) {
  let framebuffer = null;
  let skyFramebuffer = null;
  let skyTexture = null;
  let textures = [];
  let size = null; // [width, height, geometryWidth, geometryHeight]
  const floatTarget = (format, w, h) => {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, w, h);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return texture;
  };
  return {
    /** Makes the targets; returns true if they were (re)allocated (their content is then undefined). */
    ensure(width, height, geometryWidth = width, geometryHeight = height) {
      const wanted = [width, height, geometryWidth, geometryHeight];
      if (framebuffer && wanted.every((n, i) => n === size[i])) return false;
      this.dispose();
      framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      textures = Array.from({ length: GEOMETRY_TARGETS }, (_, i) => {
        const texture = floatTarget(gl.RGBA32F, geometryWidth, geometryHeight);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, texture, 0);
        return texture;
      });
      gl.drawBuffers(textures.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
      let status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      skyTexture = floatTarget(gl.RGBA16F, width, height);
      skyFramebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, skyFramebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, skyTexture, 0);
      if (status === gl.FRAMEBUFFER_COMPLETE) status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (status !== gl.FRAMEBUFFER_COMPLETE) {
        this.dispose();
        throw new Error(`createBlackHole: the geometry targets are incomplete (status 0x${status.toString(16)})`);
      }
      size = wanted;
      return true;
    },
    get framebuffer() {
      return framebuffer;
    },
    /** [width, height] of the geometry targets, or null before any. */
    get geometrySize() {
      return size ? [size[2], size[3]] : null;
    },
    /** The sky pass's target. */
    get skyFramebuffer() {
      return skyFramebuffer;
    },
    /** GPU memory the targets hold. */
    get bytes() {
      return size ? size[2] * size[3] * GEOMETRY_PIXEL_BYTES + size[0] * size[1] * SKY_PIXEL_BYTES : 0;
    },
    /** { uGeometry0 … uGeometry3, uSkyLight } for setUniforms. */
    get uniforms() {
      return { ...Object.fromEntries(textures.map((texture, i) => [`uGeometry${i}`, texture])), uSkyLight: skyTexture };
    },
    dispose() {
      if (framebuffer) gl.deleteFramebuffer(framebuffer);
      if (skyFramebuffer) gl.deleteFramebuffer(skyFramebuffer);
      for (const texture of textures) gl.deleteTexture(texture);
      if (skyTexture) gl.deleteTexture(skyTexture);
      framebuffer = skyFramebuffer = skyTexture = null;
      textures = [];
      size = null;
    },
  };
}
