// in:   a direction at infinity, or g at the first crossing
// out:  RGBA bytes of the 'direction' and 'shift' outputs
// twin: src/physics/encode.js
//
// The 'direction' output: the escaped ray's direction at infinity packed into
// RGBA bytes for tests and tools; twin of src/physics/encode.js. Octahedral
// mapping (Meyer et al. 2010) to two 16-bit numbers, R·256 + G and B·256 + A,
// good to about 5e-5 rad.

// The 'shift' output: g at the ray's first crossing of the disk's annulus as
// one 16-bit number (R·256 + G) of g / SHIFT_RANGE, B = 1 where the ray
// crossed it; twin: encodeShift in src/physics/encode.js.
const float SHIFT_RANGE = 4.0;
vec4 encodeShift(float g, bool crossed) {
  uint q = uint(round(clamp(g / SHIFT_RANGE, 0.0, 1.0) * 65535.0));
  return vec4(float(q >> 8u) / 255.0, float(q & 255u) / 255.0, crossed ? 1.0 : 0.0, 1.0);
}

vec4 encodeDirection(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 e = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  uvec2 q = uvec2(round(clamp(e * 0.5 + 0.5, 0.0, 1.0) * 65535.0));
  return vec4(vec2(q.x >> 8u, q.x & 255u), vec2(q.y >> 8u, q.y & 255u)) * (1.0 / 255.0);
}
