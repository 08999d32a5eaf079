// The disk's noise baked into a texture (shaders/diskNoise.glsl, bake.frag):
// one small render pass per disk, redone only when the disk's radii change.
// The phase axis wraps (REPEAT), ln r spans [ln inner, ln outer]; both are
// sampled bilinearly, so the texture must resolve the finest octave's cells:
// DISK_TEXELS_PER_CELL texels across each (chosen by measurement, README).
// With mip levels (textures: 'filtered', where the context renders to float
// targets): the two layers in RG16F, so that the shading pass reads the
// texture averaged over each pixel's footprint on the gas; else both packed
// 16-bit into RGBA8, one level, which cannot be averaged.

import { createProgramInfoFromProgram, setUniforms } from 'twgl.js';
import { DISK_NOISE_OCTAVES, DISK_RING_CELLS, DISK_STREAK_CELLS } from '../../physics/constants.js';
import { startProgram } from '../program/program.js';
import { bakeSource, vertexSource } from '../program/shaderSource.js';

/** Texels per cell of the finest octave, along both axes. */
export const DISK_TEXELS_PER_CELL = 3;

/** The texture's size for a disk: { width (phase), height (ln r), lnInner, span }, within maxSize. */
export function diskTextureSize(disk, maxSize = 4096, texelsPerCell = DISK_TEXELS_PER_CELL) {
  const finest = 2 ** (DISK_NOISE_OCTAVES - 1);
  const span = Math.log(disk.outer / disk.inner);
  return {
    width: Math.min(maxSize, Math.ceil(DISK_STREAK_CELLS * finest * texelsPerCell)),
    height: Math.min(maxSize, Math.max(2, Math.ceil(span * DISK_RING_CELLS * finest * texelsPerCell))),
    lnInner: Math.log(disk.inner),
    span,
  };
}

/** GPU memory of the disk's texture of `size`: each level's texels × 4 bytes. */
export function diskTextureBytes({ width, height }, mipmapped) {
  let bytes = 0;
  for (let level = 0; level < (mipmapped ? levelsOf(width, height) : 1); level++) bytes += Math.max(1, width >> level) * Math.max(1, height >> level) * 4;
  return bytes;
}

/** Mip levels of a full chain for a width × height texture. */
const levelsOf = (width, height) => Math.floor(Math.log2(Math.max(width, height))) + 1;

export function createDiskTexture(gl, drawTriangle, { texelsPerCell = DISK_TEXELS_PER_CELL } = {}) {
  const programs = new Map(); // one bake program per format
  let texture = null;
  let framebuffer = null;
  let key = '';
  let size = null;
  let mipmapped = false;
  let bakes = 0;
  const maxSize = gl.getParameter(gl.MAX_TEXTURE_SIZE); // asked once: a GL query per frame can stall
  const bakeProgram = () => {
    if (!programs.has(mipmapped)) {
      const program = startProgram(gl, vertexSource(), bakeSource(mipmapped ? ['EFFECT_DISK', 'DISK_TEXTURE_MIPMAPPED'] : 'EFFECT_DISK', 'bake.frag'), null).finish();
      programs.set(mipmapped, { program, info: createProgramInfoFromProgram(gl, program) });
    }
    return programs.get(mipmapped);
  };
  return {
    /**
     * Bakes the texture for `disk` unless it is baked already, `withMips`
     * (DISK_TEXTURE_MIPMAPPED in the programs that read it) in RG16F with its
     * mip levels; returns { texture, range: [lnInner, 1/span], size }.
     */
    update(disk, withMips = false) {
      const wanted = diskTextureSize(disk, maxSize, texelsPerCell);
      const wantedKey = `${wanted.width}x${wanted.height}/${wanted.lnInner}/${wanted.span}/${withMips}`;
      if (wantedKey !== key) {
        if (!texture || size.width !== wanted.width || size.height !== wanted.height || mipmapped !== withMips) {
          mipmapped = withMips;
          if (texture) gl.deleteTexture(texture);
          texture = gl.createTexture();
          gl.bindTexture(gl.TEXTURE_2D, texture);
          gl.texStorage2D(gl.TEXTURE_2D, mipmapped ? levelsOf(wanted.width, wanted.height) : 1, mipmapped ? gl.RG16F : gl.RGBA8, wanted.width, wanted.height);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, mipmapped ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
          framebuffer ??= gl.createFramebuffer();
          gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
          gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
        }
        size = wanted;
        const { program, info } = bakeProgram();
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.viewport(0, 0, size.width, size.height);
        gl.useProgram(program);
        setUniforms(info, { uBakeSize: [size.width, size.height], uDiskNoiseBake: [size.lnInner, size.span] });
        drawTriangle();
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        if (mipmapped) {
          gl.bindTexture(gl.TEXTURE_2D, texture);
          gl.generateMipmap(gl.TEXTURE_2D);
        }
        key = wantedKey;
        bakes += 1;
      }
      return { texture, range: [size.lnInner, 1 / size.span], size };
    },
    get bakes() {
      return bakes;
    },
    /** GPU memory the texture holds: 4 bytes a texel either way (RG16F or RGBA8), and a third more for the mip levels. */
    get bytes() {
      return texture ? diskTextureBytes(size, mipmapped) : 0;
    },
    dispose() {
      for (const { program } of programs.values()) gl.deleteProgram(program);
      programs.clear();
      if (texture) gl.deleteTexture(texture);
      if (framebuffer) gl.deleteFramebuffer(framebuffer);
      texture = framebuffer = null;
      key = '';
    },
  };
}
