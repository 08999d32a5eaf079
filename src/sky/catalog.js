// in:   the baked sky file (scripts/sky-data.mjs writes it)
// out:  its stars { direction (equatorial), magnitude, bv } and the Milky Way's cube faces
//
// The file's layout, stated once (little-endian):
//   header, 16 bytes: 'BHSK', u16 version (1), u16 texels across a Milky Way
//     face, u32 the number of stars, u32 reserved;
//   each star, 8 bytes, brightest first: its equatorial direction (x towards
//     right ascension 0h, y towards 6h, z the north celestial pole, J2000)
//     octahedrally encoded in two u16, i16 V magnitude × 1000, i16 B−V × 1000
//     (−32768: not measured);
//   the Milky Way: six faces × size² u8, the contours' count 0…5 as 0…255, in
//     OpenGL's cube-map face order and orientation, the cube's axes the
//     catalogue's turned so that x stays, z (north) becomes y and y becomes −z.
// The loader fetches the file once per URL, however many renderers ask.

import { fromUnorm16, octDecode, octEncode, toUnorm16 } from '../physics/encode.js';

export const SKY_VERSION = 1;
export const MILKY_WAY_FACE = 128;
const HEADER = 16;
const STAR_BYTES = 8;
const NO_BV = -32768;

/** The default file, beside this module (in dist/lib/ beside the bundle; served under the dev server). */
export const skyUrl = () => new URL('./sky.bin', import.meta.url);

/** The direction of cube-map face `face` (0…5: +x, −x, +y, −y, +z, −z) at (s, t) in [0, 1] (OpenGL ES 3.0, table 3.21). */
export function cubeFaceDirection(face, s, t) {
  const sc = 2 * s - 1;
  const tc = 2 * t - 1;
  const d = [[1, -tc, -sc], [-1, -tc, sc], [sc, 1, tc], [sc, -1, -tc], [sc, -tc, 1], [-sc, -tc, -1]][face];
  const n = Math.hypot(d[0], d[1], d[2]);
  return [d[0] / n, d[1] / n, d[2] / n];
}


/** Stars ({ ra, dec } in radians, magnitude, bv) and the Milky Way's faces → the file's bytes. */
export function encodeSky(stars, milkyWay, faceSize = MILKY_WAY_FACE) {
  if (milkyWay.length !== 6 * faceSize * faceSize) throw new RangeError(`encodeSky: expected ${6 * faceSize * faceSize} Milky Way texels, got ${milkyWay.length}`);
  const bytes = new Uint8Array(HEADER + STAR_BYTES * stars.length + milkyWay.length);
  const view = new DataView(bytes.buffer);
  bytes.set([66, 72, 83, 75]); // 'BHSK'
  view.setUint16(4, SKY_VERSION, true);
  view.setUint16(6, faceSize, true);
  view.setUint32(8, stars.length, true);
  stars.forEach((star, i) => {
    const at = HEADER + STAR_BYTES * i;
    const cd = Math.cos(star.dec);
    const [u, v] = octEncode([cd * Math.cos(star.ra), cd * Math.sin(star.ra), Math.sin(star.dec)]);
    view.setUint16(at, toUnorm16(u), true);
    view.setUint16(at + 2, toUnorm16(v), true);
    view.setInt16(at + 4, Math.round(star.magnitude * 1000), true);
    view.setInt16(at + 6, Number.isFinite(star.bv) ? Math.round(star.bv * 1000) : NO_BV, true);
  });
  bytes.set(milkyWay, HEADER + STAR_BYTES * stars.length);
  return bytes;
}

/** The file's bytes → { stars: [{ direction, magnitude, bv }], milkyWay: Uint8Array, faceSize }. */
export function decodeSky(buffer) {
  const bytes = new Uint8Array(buffer);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < HEADER || String.fromCharCode(...bytes.subarray(0, 4)) !== 'BHSK') throw new Error('sky: not a baked sky file (no BHSK header)');
  const version = view.getUint16(4, true);
  if (version !== SKY_VERSION) throw new Error(`sky: file version ${version}, this renderer reads ${SKY_VERSION}`);
  const faceSize = view.getUint16(6, true);
  const count = view.getUint32(8, true);
  const expected = HEADER + STAR_BYTES * count + 6 * faceSize * faceSize;
  if (bytes.length !== expected) throw new Error(`sky: the file holds ${bytes.length} bytes, its header says ${expected}`);
  const stars = new Array(count);
  for (let i = 0; i < count; i++) {
    const at = HEADER + STAR_BYTES * i;
    const bv = view.getInt16(at + 6, true);
    stars[i] = {
      direction: octDecode([fromUnorm16(view.getUint16(at, true)), fromUnorm16(view.getUint16(at + 2, true))]),
      magnitude: view.getInt16(at + 4, true) / 1000,
      bv: bv === NO_BV ? null : bv / 1000,
    };
  }
  return { stars, milkyWay: bytes.slice(HEADER + STAR_BYTES * count), faceSize };
}

const loads = new Map();

/** The decoded sky at `url` (the default file unless given), fetched once per URL. */
export function loadSky(url = skyUrl()) {
  const key = String(url);
  if (!loads.has(key)) {
    const load = fetch(key)
      .catch((error) => {
        throw new Error(`sky: could not load ${key} (${error.message})`);
      })
      .then((response) => {
        if (!response.ok) throw new Error(`sky: could not load ${key} (HTTP ${response.status})`);
        return response.arrayBuffer();
      })
      .then(decodeSky);
    load.catch(() => loads.delete(key)); // a failed load may be tried again
    loads.set(key, load);
  }
  return loads.get(key);
}
