// in:   a direction at infinity, or g
// out:  RGBA bytes of the 'direction' and 'shift' outputs, and their decoding
// twin: shaders/encode.glsl
//
// Packing of the renderer's 'direction' output; twin of shaders/encode.glsl.
// Octahedral mapping (Meyer et al. 2010) of a unit vector to two 16-bit
// numbers, stored as RGBA bytes (R·256 + G, B·256 + A).

/** The 'shift' output's range: g from 0 to SHIFT_RANGE in 16 bits (twin: encode.glsl). */
export const SHIFT_RANGE = 4;

/** g at a ray's first disk crossing → the RGBA bytes the shader writes (B = 255 where it crossed). */
export function encodeShift(g, crossed) {
  const q = Math.round(Math.min(1, Math.max(0, g / SHIFT_RANGE)) * 65535);
  return [q >> 8, q & 255, crossed ? 255 : 0, 255];
}

/** The 'shift' output's bytes → { g, crossed }. */
export const decodeShift = (r, g, b) => ({ g: ((r * 256 + g) / 65535) * SHIFT_RANGE, crossed: b === 255 });

/** A unit vector → two numbers in [−1, 1] (the octahedral map; octEncode in shaders/gbuffer.glsl is its twin). */
export function octEncode([x, y, z]) {
  const l1 = Math.abs(x) + Math.abs(y) + Math.abs(z);
  const u = x / l1;
  const v = y / l1;
  return z >= 0 ? [u, v] : [(1 - Math.abs(v)) * (u >= 0 ? 1 : -1), (1 - Math.abs(u)) * (v >= 0 ? 1 : -1)];
}

/** Two numbers in [−1, 1] → the unit vector they encode (octDecode in shaders/gbuffer.glsl). */
export function octDecode([u, v]) {
  const z = 1 - Math.abs(u) - Math.abs(v);
  const [x, y] = z >= 0 ? [u, v] : [(1 - Math.abs(v)) * (u >= 0 ? 1 : -1), (1 - Math.abs(u)) * (v >= 0 ? 1 : -1)];
  const n = Math.hypot(x, y, z);
  return [x / n, y / n, z / n];
}

/** A number in [−1, 1] → 16 bits (0…65535), and back: an octahedral coordinate as the 'direction' output and the baked sky store it. */
export const toUnorm16 = (e) => Math.round(Math.min(1, Math.max(0, e * 0.5 + 0.5)) * 65535);
export const fromUnorm16 = (q) => (q / 65535) * 2 - 1;

/** RGBA bytes → the unit direction they encode. */
export const decodeDirection = (r, g, b, a) => octDecode([fromUnorm16(r * 256 + g), fromUnorm16(b * 256 + a)]);

/** A unit direction → the RGBA bytes the shader writes for it. */
export function encodeDirection(d) {
  const [qx, qy] = octEncode(d).map(toUnorm16);
  return [qx >> 8, qx & 255, qy >> 8, qy & 255];
}
