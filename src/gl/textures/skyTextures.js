// The real sky on the GL context: the star index's four textures (its cells,
// their star records, those stars' light and their colour at rest: src/physics/starIndex.js), the stars' mean radiance as
// a mipmapped cube map (src/sky/starDensity.js) and the Milky Way's cube map
// (src/sky/catalog.js), uploaded again only when the stars or their
// orientation change (the CPU's part is src/gl/frame/skyState.js's). Read by
// shaders/stars.glsl and sky.glsl.

import { STAR_CELLS, STAR_CELL_ROWS, STAR_TEXTURE_WIDTH } from '../../physics/starIndex.js';
import { rendererToCube, transpose } from '../../physics/skyFrame.js';
import { STAR_DENSITY_FACE } from '../../sky/starDensity.js';

const FLOAT_FORMATS = { r: ['R32F', 'RED'], rg: ['RG32F', 'RG'], rgb: ['RGB32F', 'RGB'], rgba: ['RGBA32F', 'RGBA'] };
/** The index's arrays with a texel per entry (src/physics/starIndex.js), and each one's float channels. */
const ENTRY_FORMATS = { records: 'rgba', light: 'rg', colour: 'rgb' };
const ENTRY_BYTES = Object.values(ENTRY_FORMATS).reduce((sum, format) => sum + 4 * format.length, 0);
/** Rows of STAR_TEXTURE_WIDTH texels that `entries` entries fill. */
const entryRows = (entries) => Math.max(1, Math.ceil(entries / STAR_TEXTURE_WIDTH));

function dataTexture(gl, format, width, height, data) {
  const [internal, layout] = FLOAT_FORMATS[format];
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl[internal], width, height);
  gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl[layout], gl.FLOAT, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  return texture;
}

function cubeTexture(gl, format, size, levels) {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
  gl.texStorage2D(gl.TEXTURE_CUBE_MAP, levels, format, size, size);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return texture;
}

const log2 = (n) => Math.round(Math.log2(n));

/** GPU memory of the stars' textures for an index of `entries` records: the cells (their rows' bounds, R32F), the records (RGBA32F rows), their light (RG32F rows) and colour at rest (RGB32F rows), the density's mip chain (RGBA16F, 4/3 of its base). */
export const starTextureBytes = (entries) =>
  4 * (STAR_CELL_ROWS + 1) * 6 * STAR_CELLS * STAR_CELLS + ENTRY_BYTES * STAR_TEXTURE_WIDTH * entryRows(entries) + Math.round((6 * STAR_DENSITY_FACE * STAR_DENSITY_FACE * 8 * 4) / 3);
/** GPU memory of the Milky Way's cube map (R8, with its mip chain). */
export const milkyWayBytes = (faceSize) => Math.round((6 * faceSize * faceSize * 4) / 3);

export function createSkyTextures(gl) {
  let stars = null; // { key, cells, records, density, entries, bytes }
  let milkyWay = null; // { key, texture, bytes }
  const free = (part) => {
    if (!part) return;
    for (const t of part.textures) gl.deleteTexture(t);
  };

  function starTextures({ key, stars: list, index, levels }) {
    if (stars?.key === key) return stars;
    free(stars);
    const rows = entryRows(index.entries);
    // An entry's numbers as texels in whole rows of STAR_TEXTURE_WIDTH, the last row padded.
    const entryTexture = (name) => {
      const format = ENTRY_FORMATS[name];
      const padded = new Float32Array(format.length * STAR_TEXTURE_WIDTH * rows);
      padded.set(index[name]);
      return dataTexture(gl, format, STAR_TEXTURE_WIDTH, rows, padded);
    };
    const cells = dataTexture(gl, 'r', (STAR_CELL_ROWS + 1) * STAR_CELLS, 6 * STAR_CELLS, index.cells);
    const recordTexture = entryTexture('records');
    const lightTexture = entryTexture('light');
    const colourTexture = entryTexture('colour');
    const density = cubeTexture(gl, gl.RGBA16F, STAR_DENSITY_FACE, levels.length);
    levels.forEach((faces, level) => {
      const n = STAR_DENSITY_FACE >> level;
      faces.forEach((data, face) => gl.texSubImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, level, 0, 0, n, n, gl.RGBA, gl.FLOAT, data));
    });
    stars = { key, textures: [cells, recordTexture, lightTexture, colourTexture, density], cells, records: recordTexture, light: lightTexture, colour: colourTexture, density, count: list.length, bytes: starTextureBytes(index.entries) };
    return stars;
  }

  function milkyWayTexture(catalog) {
    const key = catalog ? 'catalog' : 'empty';
    if (milkyWay?.key === key) return milkyWay;
    free(milkyWay);
    const size = catalog?.faceSize ?? 1;
    const texture = cubeTexture(gl, gl.R8, size, log2(size) + 1);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    for (let face = 0; face < 6; face++) {
      const data = catalog ? catalog.milkyWay.subarray(face * size * size, (face + 1) * size * size) : new Uint8Array(1);
      gl.texSubImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, 0, 0, size, size, gl.RED, gl.UNSIGNED_BYTE, data);
    }
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    gl.generateMipmap(gl.TEXTURE_CUBE_MAP);
    milkyWay = { key, textures: [texture], texture, bytes: milkyWayBytes(size) };
    return milkyWay;
  }

  return {
    /**
     * The uniforms of the sky for `scene.sky` (resolved: { galaxy,
     * orientation, … }), `prepared` its stars as the CPU made them
     * ({ key, stars, index, levels }: src/gl/frame/skyState.js) and `catalog`
     * the loaded catalogue (or null).
     */
    uniforms({ orientation, galaxy }, prepared, catalog) {
      const u = {};
      const s = starTextures(prepared);
      Object.assign(u, { uStarCells: s.cells, uStarRecords: s.records, uStarLight: s.light, uStarColour: s.colour, uStarDensity: s.density });
      if (galaxy === 'catalog') {
        u.uMilkyWay = milkyWayTexture(catalog).texture;
        u.uSkyToCube = transpose(rendererToCube(orientation)).flat(); // GLSL's mat3 is column-major
      }
      return u;
    },
    /** The stars' count in the textures now (0 before the first frame). */
    get starCount() {
      return stars?.count ?? 0;
    },
    get bytes() {
      return (stars?.bytes ?? 0) + (milkyWay?.bytes ?? 0);
    },
    dispose() {
      free(stars);
      free(milkyWay);
      stars = milkyWay = null;
    },
  };
}
