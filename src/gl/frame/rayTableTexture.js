// The camera radius's ray table (src/physics/rayTable.js) as the geometry
// pass reads it (shaders/rayTable.glsl): an RG32F texture, built on the CPU
// and uploaded again only when the camera's radius or the preset's step rule
// changes (a zoom or a fall, not a turn, a tilt or a roll).

import { TABLE_ROWS, TABLE_WIDTH, buildRayTable } from '../../physics/rayTable.js';
import { stepUniforms } from './uniforms.js';

/** GPU memory the table holds: 2·TABLE_ROWS rows of TABLE_WIDTH RG32F texels. */
export const RAY_TABLE_BYTES = 2 * TABLE_ROWS * TABLE_WIDTH * 8;

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());
// The numbers a table's march reads are the step rule's uniforms, as the geometry pass's are.
const builtFor = (r0, rule) => JSON.stringify([r0, stepUniforms(rule)]);

export function createRayTableTexture(gl) {
  let texture = null;
  let key = null;
  let uniforms = null;
  let buildMs = null;
  return {
    /** Whether the texture holds the table for radius r0 and `rule` now (no build needed). */
    holds(r0, rule) {
      return key === builtFor(r0, rule);
    },
    /** ms the last table took to build and upload (on the CPU), or null before any. */
    get buildMs() {
      return buildMs;
    },
    /** { uRayTable, uRayTableKeys, uRayTableStep } for a camera at radius r0 and the plane preset `rule`. */
    uniforms(r0, rule) {
      const wanted = builtFor(r0, rule);
      if (wanted === key) return uniforms;
      const started = now();
      const { keys, data } = buildRayTable(r0, rule);
      if (!texture) {
        texture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RG32F, TABLE_WIDTH, 2 * TABLE_ROWS);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      }
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, TABLE_WIDTH, 2 * TABLE_ROWS, gl.RG, gl.FLOAT, data);
      gl.bindTexture(gl.TEXTURE_2D, null);
      buildMs = now() - started;
      key = wanted;
      uniforms = { uRayTable: texture, uRayTableKeys: [Math.cos(keys.psiCrit), Math.sin(keys.psiCrit), keys.first[0], keys.first[1]], uRayTableStep: keys.step };
      return uniforms;
    },
    get bytes() {
      return texture ? RAY_TABLE_BYTES : 0;
    },
    dispose() {
      if (texture) gl.deleteTexture(texture);
      texture = null;
      key = null;
      uniforms = null;
    },
  };
}
