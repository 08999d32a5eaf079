// The split frame (shaders/gbuffer.glsl, shade.glsl): a geometry pass that
// marches every pixel's ray into four RGBA32F render targets, and a shading
// pass that colours them. While the camera, the size, the preset and the
// geometry's options stay, a new frame (the disk turning, a new exposure) is
// the shading pass alone. Here: which scenes and browsers can split, the two
// programs' defines, and the render targets.

import { buildDefines } from '../program/defines.js';

/** Render targets of the geometry pass; GBUFFER_CROSSINGS = this − 1 disk crossings each. */
export const GEOMETRY_TARGETS = 4;
/**
 * One more where the browser draws to that many (most do; WebGL2 promises 4):
 * each escaped ray's direction at infinity, so that a camera turned about the
 * spin axis keeps the marched rays (src/physics/symmetry.js) and looks the sky up again.
 */
export const TURN_TARGETS = GEOMETRY_TARGETS + 1;
/** Pixels across a block of the rays pass (one point each), where the GPU draws points that large. */
export const RAYS_BLOCK = 2;

/**
 * The effects the geometry pass depends on (the march, and the sky, looked up
 * there once per ray); every other switch acts in the shading pass alone. A
 * moving camera's sky is shifted, and its shift obeys three more switches.
 */
export const GEOMETRY_EFFECTS = Object.freeze(['lensing', 'disk', 'stars', 'galaxy']);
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
 * The defines of the split's three programs: { geometry, shade, rays }, each
 * { header, key }; with `turns` (the direction target) the geometry pass
 * writes each ray's direction too, and two more, { shadeTurned, raysTurned },
 * draw a camera turned about the spin axis from it (compiled when a camera first turns).
 */
export function splitDefines(scene, raysBlock = RAYS_BLOCK, turns = false) {
  const base = { quality: scene.quality, cameraModel: scene.cameraModel, kerr: scene.kerr !== null, output: 'color', moving: scene.moving, turns };
  const effects = scene.options.effects;
  const inGeometry = (name) => GEOMETRY_EFFECTS.includes(name) || (scene.moving && MOVING_SKY_EFFECTS.includes(name));
  const geometryEffects = Object.fromEntries(Object.keys(effects).map((name) => [name, inGeometry(name) && effects[name]]));
  const geometry = buildDefines({ ...base, effects: geometryEffects, textures: 'procedural', pass: 'geometry', galaxyBaked: scene.options.textures === 'baked' });
  const shade = buildDefines({ ...base, effects, textures: scene.options.textures, pass: 'shade' });
  const rays = buildDefines({ ...base, effects, textures: scene.options.textures, pass: 'rays', antialias: scene.options.antialias, raysBlock });
  if (!turns) return { geometry, shade, rays };
  const shadeTurned = buildDefines({ ...base, effects, textures: scene.options.textures, pass: 'shade', turned: true });
  const raysTurned = buildDefines({ ...base, effects, textures: scene.options.textures, pass: 'rays', antialias: scene.options.antialias, raysBlock, turned: true });
  return { geometry, shade, rays, shadeTurned, raysTurned };
}

/** What the browser offers the split: { floatTargets, drawBuffers, raysBlock }. */
export function splitCapabilities(gl) {
  const floatTargets = Boolean(gl.getExtension('EXT_color_buffer_float'));
  const drawBuffers = Math.min(gl.getParameter(gl.MAX_DRAW_BUFFERS), gl.getParameter(gl.MAX_COLOR_ATTACHMENTS));
  const maxPoint = gl.getParameter(gl.ALIASED_POINT_SIZE_RANGE)[1];
  return { floatTargets, drawBuffers, raysBlock: maxPoint >= RAYS_BLOCK ? RAYS_BLOCK : 1, turns: drawBuffers >= TURN_TARGETS };
}

/** The geometry targets, (re)allocated at the drawing buffer's size; with `turns` the direction target too (RG32F: octahedral). */
export function createGeometryTargets(gl, turns = false) {
  let framebuffer = null;
  let textures = [];
  let width = 0;
  let height = 0;
  return {
    /** Makes the targets width × height; returns true if they were (re)allocated (their content is then undefined). */
    ensure(w, h) {
      if (framebuffer && w === width && h === height) return false;
      this.dispose();
      framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      textures = Array.from({ length: turns ? TURN_TARGETS : GEOMETRY_TARGETS }, (_, i) => {
        const texture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.texStorage2D(gl.TEXTURE_2D, 1, i < GEOMETRY_TARGETS ? gl.RGBA32F : gl.RG32F, w, h);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, texture, 0);
        return texture;
      });
      gl.drawBuffers(textures.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (status !== gl.FRAMEBUFFER_COMPLETE) {
        this.dispose();
        throw new Error(`createBlackHole: the geometry targets are incomplete (status 0x${status.toString(16)})`);
      }
      width = w;
      height = h;
      return true;
    },
    get framebuffer() {
      return framebuffer;
    },
    /** GPU memory the targets hold: 16 bytes a pixel for each RGBA32F one, 8 for the RG32F direction target. */
    get bytes() {
      return width * height * (16 * Math.min(textures.length, GEOMETRY_TARGETS) + 8 * Math.max(0, textures.length - GEOMETRY_TARGETS));
    },
    /** { uGeometry0 … uGeometry3 (… uGeometry4) } for setUniforms. */
    get uniforms() {
      return Object.fromEntries(textures.map((texture, i) => [`uGeometry${i}`, texture]));
    },
    dispose() {
      if (framebuffer) gl.deleteFramebuffer(framebuffer);
      for (const texture of textures) gl.deleteTexture(texture);
      framebuffer = null;
      textures = [];
      width = height = 0;
    },
  };
}
