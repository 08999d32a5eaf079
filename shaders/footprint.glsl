// in:   a pixel, its direction at infinity and its neighbours' (the geometry targets), or the quad's derivatives
// out:  its footprint on the sky: the change of direction per pixel across and down
// twin: src/physics/footprint.js (pixelSolidAngle, neighbourFootprint)
//
// A pixel is a cone: the lens maps it onto a patch of sky whose size is the
// lens map's Jacobian, measured from the directions of its neighbours of the
// same fate and image (gbuffer.glsl's code and sweep). Where an axis has no such
// neighbour it takes the other's, turned a quarter round; with none at all the
// footprint is the camera's own pixel, round.

struct Footprint {
  vec3 dx;  // per pixel rightwards
  vec3 dy;  // per pixel downwards (or upwards: the sign never matters)
};

// The solid angle of the camera's pixel: pixelAngle² cos³θ off the axis.
float pixelSolidAngle(vec2 pixel) {
  vec2 s = vec2(2.0 * pixel.x / uResolution.x - 1.0, 1.0 - 2.0 * pixel.y / uResolution.y);
  s *= uTanHalfFov * vec2(uResolution.x / uResolution.y, 1.0);
  return uPixelAngle * uPixelAngle * pow(1.0 + dot(s, s), -1.5);
}

vec3 tangentAxis(vec3 d) {
  return normalize(cross(abs(d.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), d));
}

Footprint roundFootprint(vec3 d) {
  vec3 e1 = tangentAxis(d);
  return Footprint(e1 * uPixelAngle, cross(d, e1) * uPixelAngle);
}

// Either axis may be missing (has*: whether it was measured).
Footprint completeFootprint(vec3 d, vec3 dx, bool hasX, vec3 dy, bool hasY) {
  if (!hasX && !hasY) return roundFootprint(d);
  if (!hasX) dx = cross(dy, d);
  if (!hasY) dy = cross(d, dx);
  return Footprint(dx, dy);
}

#if defined(PASS_SKY) || defined(PASS_RAYS) || defined(PASS_SHADE)
// Neighbours whose sweeps differ by more than this belong to another image of the sky.
const float FOOTPRINT_SWEEP = 1.5707963;  // rad

// The stored direction at `texel` if that pixel is a neighbour of the same fate, crossings and image as `word`.
bool neighbourDirection(ivec2 texel, float word, out vec3 d) {
  d = vec3(0.0);
  if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, ivec2(uResolution)))) return false;
  vec4 g = geometry0At(texel);
  if (floor(g.w) != floor(word) || abs(fract(g.w) - fract(word)) * SWEEP_RANGE > FOOTPRINT_SWEEP) return false;
  d = turnAbout(octDecode(g.xy));
  return true;
}

// One axis from the two neighbours along it: central where both count, one-sided where one does.
bool footprintAxis(ivec2 texel, ivec2 step, float word, vec3 d, out vec3 axis) {
  vec3 minus;
  vec3 plus;
  bool hasMinus = neighbourDirection(texel - step, word, minus);
  bool hasPlus = neighbourDirection(texel + step, word, plus);
  axis = hasMinus && hasPlus ? 0.5 * (plus - minus) : hasPlus ? plus - d : minus - d;
  if (hasMinus && !hasPlus) axis = d - minus;
  return hasMinus || hasPlus;
}

// The footprint of the escaped pixel at `texel`, of direction d (turned) and geometry code `word`.
Footprint skyFootprint(ivec2 texel, vec3 d, float word) {
  vec3 dx;
  vec3 dy;
  bool hasX = footprintAxis(texel, ivec2(1, 0), word, d, dx);
  bool hasY = footprintAxis(texel, ivec2(0, 1), word, d, dy);
  return completeFootprint(d, dx, hasX, dy, hasY);
}

#ifdef DISK_TEXTURE_MIPMAPPED
// Crossing i of the pixel at `texel` on the disk's plane (x, z), turned, if that pixel is a neighbour
// of the same fate, crossings and image as `word` (its crossing i is then the same image of the gas).
bool neighbourCrossing(ivec2 texel, float word, int i, out vec2 xz) {
  xz = vec2(0.0);
  if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, ivec2(uResolution)))) return false;
  float other = geometry0At(texel).w;
  if (floor(other) != floor(word) || abs(fract(other) - fract(word)) * SWEEP_RANGE > FOOTPRINT_SWEEP) return false;
  vec4 c = crossingAt(texel, i);
  xz = turnAbout(vec3(c.x, 0.0, c.y)).xz;
  return true;
}

vec2 crossingAxis(ivec2 texel, ivec2 step, float word, int i, vec2 centre) {
  vec2 minus;
  vec2 plus;
  bool hasMinus = neighbourCrossing(texel - step, word, i, minus);
  bool hasPlus = neighbourCrossing(texel + step, word, i, plus);
  return hasMinus && hasPlus ? 0.5 * (plus - minus) : hasPlus ? plus - centre : hasMinus ? centre - minus : vec2(0.0);
}

// The pixel's footprint on the disk's plane at its crossing i (at `centre`, turned): the change of
// the crossing point per pixel across (xy) and down (zw); an axis with no such neighbour is 0, so
// the texture is read at its finest there (twin: neighbourFootprint in src/physics/footprint.js).
vec4 diskFootprint(ivec2 texel, float word, int i, vec2 centre) {
  return vec4(crossingAxis(texel, ivec2(1, 0), word, i, centre), crossingAxis(texel, ivec2(0, 1), word, i, centre));
}
#endif
#endif
