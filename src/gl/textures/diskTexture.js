// The disk's noise baked into a texture (shaders/diskNoise.glsl, bake.frag):
// one small render pass per disk, redone only when the disk's radii change.
// The phase axis wraps (REPEAT), ln r spans [ln inner, ln outer]; both are
// sampled bilinearly, so the texture must resolve the finest octave's cells:
// DISK_TEXELS_PER_CELL texels across each (chosen by measurement, README).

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

export function createDiskTexture(gl, drawTriangle, texelsPerCell = DISK_TEXELS_PER_CELL) {
  let program = null;
  let programInfo = null;
  let texture = null;
  let framebuffer = null;
  let key = '';
  let size = null;
  let bakes = 0;
  const maxSize = gl.getParameter(gl.MAX_TEXTURE_SIZE); // asked once: a GL query per frame can stall
  return {
    /** Bakes the texture for `disk` unless it is baked already; returns { texture, range: [lnInner, 1/span] }. */
    update(disk) {
      const wanted = diskTextureSize(disk, maxSize, texelsPerCell);
      const wantedKey = `${wanted.width}x${wanted.height}/${wanted.lnInner}/${wanted.span}`;
      if (wantedKey !== key) {
        if (!program) {
          program = startProgram(gl, vertexSource(), bakeSource('EFFECT_DISK', 'bake.frag'), null).finish();
          programInfo = createProgramInfoFromProgram(gl, program);
        }
        if (!texture || size.width !== wanted.width || size.height !== wanted.height) {
          if (texture) gl.deleteTexture(texture);
          texture = gl.createTexture();
          gl.bindTexture(gl.TEXTURE_2D, texture);
          gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, wanted.width, wanted.height);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
          gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
          framebuffer ??= gl.createFramebuffer();
          gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
          gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
        }
        size = wanted;
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.viewport(0, 0, size.width, size.height);
        gl.useProgram(program);
        setUniforms(programInfo, { uBakeSize: [size.width, size.height], uDiskNoiseBake: [size.lnInner, size.span] });
        drawTriangle();
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        key = wantedKey;
        bakes += 1;
      }
      return { texture, range: [size.lnInner, 1 / size.span], size };
    },
    get bakes() {
      return bakes;
    },
    /** GPU memory the texture holds (RGBA8). */
    get bytes() {
      return texture ? size.width * size.height * 4 : 0;
    },
    dispose() {
      if (program) gl.deleteProgram(program);
      if (texture) gl.deleteTexture(texture);
      if (framebuffer) gl.deleteFramebuffer(framebuffer);
      program = texture = framebuffer = null;
      key = '';
    },
  };
}
