// The galactic band's dust baked into a cube map (shaders/galaxyNoise.glsl,
// bakeGalaxy.frag): six small render passes, once per context, since the
// band does not depend on the scene. Sampled bilinearly and seamlessly across
// faces; GALAXY_FACE_TEXELS resolves the finer octave's cells (11 per radian)
// with about 15 texels each (chosen by measurement, README).

import { createProgramInfoFromProgram, setUniforms } from 'twgl.js';
import { startProgram } from '../program/program.js';
import { bakeSource, vertexSource } from '../program/shaderSource.js';

/** Texels across each face of the cube map. */
export const GALAXY_FACE_TEXELS = 256;

export function createGalaxyTexture(gl, drawTriangle, size = GALAXY_FACE_TEXELS) {
  let texture = null;
  let bakes = 0;
  return {
    /** The baked cube map (baked on the first call). */
    update() {
      if (texture) return texture;
      const program = startProgram(gl, vertexSource(), bakeSource('EFFECT_GALAXY', 'bakeGalaxy.frag'), null).finish();
      const programInfo = createProgramInfoFromProgram(gl, program);
      texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
      gl.texStorage2D(gl.TEXTURE_CUBE_MAP, 1, gl.RGBA8, size, size);
      gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
      gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
      gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.viewport(0, 0, size, size);
      gl.useProgram(program);
      for (let face = 0; face < 6; face++) {
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, texture, 0);
        setUniforms(programInfo, { uBakeSize: size, uFace: face });
        drawTriangle();
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(framebuffer);
      gl.deleteProgram(program);
      bakes += 1;
      return texture;
    },
    get bakes() {
      return bakes;
    },
    /** GPU memory the cube map holds (six RGBA8 faces). */
    get bytes() {
      return texture ? 6 * size * size * 4 : 0;
    },
    dispose() {
      if (texture) gl.deleteTexture(texture);
      texture = null;
    },
  };
}
