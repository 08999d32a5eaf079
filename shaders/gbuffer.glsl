// The split frame's geometry targets (src/gl/split.js): what the shading pass
// needs of each pixel's ray, written by the geometry pass into four RGBA32F
// render targets:
//   0: an escaped ray's direction at infinity, octahedrally encoded at float32
//      (xy: ≤ 1e-6 rad; z unused) and, in w, a code, fate + 4 ×
//      crossings (counted up to GBUFFER_CROSSINGS + 1, which means "more"; fate
//      3 marks a ray whose state went NaN or infinite), plus in its fraction
//      the azimuth the ray swept in its plane over SWEEP_RANGE (antialiasing's
//      edges: neighbours whose sweeps differ much may hide a thin image between them);
//   1…GBUFFER_CROSSINGS: each crossing of the disk's annulus, in order, as
//      (point.x, point.z, the unit direction octahedrally encoded).
// The sky pass (PASS_SKY) then writes the sky's light behind each escaped ray
// into a target of its own (RGBA16F), from the ray's direction and its
// neighbours' (footprint.glsl), so that a re-shaded frame reads it.
// A ray that crosses more often than the targets hold is re-marched by the
// shading pass if the stored crossings leave it transparent (the photon
// ring's third and later images: a thin ring of pixels).

const int GBUFFER_CROSSINGS = 3;
const float SWEEP_RANGE = 64.0;  // rad; the code (< 32) keeps 19 bits of float32 for the fraction: 1e-4 rad
const int FATE_BROKEN = 3;
// The single pass stops a ray behind gas this opaque; the shading pass stops adding crossings there too.
const float OPAQUE_TRANSMITTANCE = 0.002;

vec2 octEncode(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  return n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
}

vec3 octDecode(vec2 e) {
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}

#ifdef PASS_GEOMETRY
vec4 gCrossing[GBUFFER_CROSSINGS];
int gCrossings = 0;
float gSweep = 0.0;  // set by the plane march as it goes

float geometryWord(int fate) {
  return float(fate + 4 * min(gCrossings, GBUFFER_CROSSINGS + 1)) + clamp(gSweep / SWEEP_RANGE, 0.0, 0.999);
}

// Called by the marches at each crossing of the annulus in place of its light.
void recordCrossing(vec3 point, vec3 n) {
  if (gCrossings < GBUFFER_CROSSINGS) gCrossing[gCrossings] = vec4(point.x, point.z, octEncode(n));
  gCrossings += 1;
}

// The march may stop once the targets are full and one more crossing says "more".
bool crossingsFull() {
  return gCrossings > GBUFFER_CROSSINGS;
}
#endif

#if defined(PASS_SHADE) || defined(PASS_RAYS) || defined(PASS_SKY)
uniform highp sampler2D uGeometry0;
uniform highp sampler2D uGeometry1;
uniform highp sampler2D uGeometry2;
uniform highp sampler2D uGeometry3;
#ifndef PASS_SKY
uniform mediump sampler2D uSkyLight;  // the sky pass's target
#endif

// Stored crossing i of stored texel `texel`.
vec4 crossingTexel(ivec2 texel, int i) {
  if (i == 0) return texelFetch(uGeometry1, texel, 0);
  if (i == 1) return texelFetch(uGeometry2, texel, 0);
  return texelFetch(uGeometry3, texel, 0);
}

#ifdef GEOMETRY_SCALED
// The targets at a reduced internal scale (a memory budget: src/gl/page/memoryBudget.js),
// uGeometryScale = their size / the picture's. A picture pixel reads the 2×2 stored rays
// about it, interpolated bilinearly where all four share one fate, crossing count and image
// (sweeps within SCALED_SWEEP); anywhere else it is an edge of the lens map (the shadow's rim,
// the disk's edges, the photon ring's images), which the rays pass marches at full resolution:
// those stay sharp, and only smooth parts of the image are interpolated.
const float SCALED_SWEEP = 0.25;  // rad

// One picture pixel's 2×2 stored rays, found once and kept while the pass asks about the same pixel
// (its code word, its direction, each of its crossings): the 2×2's first stored texel; the pixel's
// bilinear weights between them (from its place f, outside [0, 1] within half a stored texel of the
// picture's border: the 2×2 is the border's, extrapolated, so that no border pixel takes its
// neighbour's ray) and the nearest of them; whether the four belong to more than one fate, crossing
// count or image (an edge); and texel 0 as the pixel reads it.
ivec2 gUpTexel = ivec2(-1);
ivec2 gUpBase;
vec4 gUpWeights;
int gUpNearest;
bool gUpEdge;
vec4 gUpG0;

ivec2 upCorner(int corner) {
  return min(gUpBase + ivec2(corner & 1, corner >> 1), textureSize(uGeometry0, 0) - 1);
}

bool sameImage(float a, float b) {
  return floor(a) == floor(b) && abs(fract(a) - fract(b)) * SWEEP_RANGE <= SCALED_SWEEP;
}

// Written out corner by corner, with no arrays: a software rasteriser indexes none of it at run time.
void upsample(ivec2 texel) {
  if (texel == gUpTexel) return;
  gUpTexel = texel;
  ivec2 size = textureSize(uGeometry0, 0);
  vec2 q = (vec2(texel) + 0.5) * uGeometryScale - 0.5;
  vec2 base = clamp(floor(q), vec2(0.0), vec2(max(size - 2, ivec2(0))));
  vec2 f = q - base;
  gUpBase = ivec2(base);
  ivec2 far = min(gUpBase + 1, size - 1);
  gUpWeights = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  gUpNearest = (f.x < 0.5 ? 0 : 1) + (f.y < 0.5 ? 0 : 2);
  vec4 g0 = texelFetch(uGeometry0, gUpBase, 0);
  vec4 g1 = texelFetch(uGeometry0, ivec2(far.x, gUpBase.y), 0);
  vec4 g2 = texelFetch(uGeometry0, ivec2(gUpBase.x, far.y), 0);
  vec4 g3 = texelFetch(uGeometry0, far, 0);
  gUpEdge = !(sameImage(g1.w, g0.w) && sameImage(g2.w, g0.w) && sameImage(g3.w, g0.w));
  if (gUpEdge) {
    gUpG0 = gUpNearest == 0 ? g0 : gUpNearest == 1 ? g1 : gUpNearest == 2 ? g2 : g3;
    return;
  }
  vec4 w = gUpWeights;
  vec3 d = w.x * octDecode(g0.xy) + w.y * octDecode(g1.xy) + w.z * octDecode(g2.xy) + w.w * octDecode(g3.xy);
  float sweep = dot(w, fract(vec4(g0.w, g1.w, g2.w, g3.w)));
  // A ray that did not escape stores (0, 0): octDecode's +z, which interpolates and encodes back to (0, 0).
  gUpG0 = vec4(octEncode(normalize(d)), 0.0, floor(g0.w) + sweep);
}

// Whether the 2×2 stored rays about `texel` belong to more than one fate, crossing count or image.
bool scaledEdge(ivec2 texel) {
  upsample(texel);
  return gUpEdge;
}

// Stored texel 0 at picture pixel `texel`: (the direction at infinity, octahedral; 0; the code
// word), interpolated, or at an edge the nearest stored ray's.
vec4 geometry0At(ivec2 texel) {
  upsample(texel);
  return gUpG0;
}

// Crossing i at picture pixel `texel`: its point and its direction interpolated, or at an edge the nearest's.
vec4 crossingAt(ivec2 texel, int i) {
  upsample(texel);
  if (gUpEdge) return crossingTexel(upCorner(gUpNearest), i);
  vec4 c0 = crossingTexel(upCorner(0), i);
  vec4 c1 = crossingTexel(upCorner(1), i);
  vec4 c2 = crossingTexel(upCorner(2), i);
  vec4 c3 = crossingTexel(upCorner(3), i);
  vec4 w = gUpWeights;
  vec2 point = w.x * c0.xy + w.y * c1.xy + w.z * c2.xy + w.w * c3.xy;
  vec3 n = w.x * octDecode(c0.zw) + w.y * octDecode(c1.zw) + w.z * octDecode(c2.zw) + w.w * octDecode(c3.zw);
  return vec4(point, octEncode(normalize(n)));
}

float geometryWord(ivec2 texel) {
  return geometry0At(clamp(texel, ivec2(0), ivec2(uResolution) - 1)).w;
}
#else
// At full scale a picture pixel's stored ray is its own.
vec4 geometry0At(ivec2 texel) {
  return texelFetch(uGeometry0, texel, 0);
}

vec4 crossingAt(ivec2 texel, int i) {
  return crossingTexel(texel, i);
}

bool scaledEdge(ivec2 texel) {
  return false;
}

float geometryWord(ivec2 texel) {
  return texelFetch(uGeometry0, clamp(texel, ivec2(0), ivec2(uResolution) - 1), 0).w;
}
#endif

// Whether the rays pass must redo this pixel: a ray the targets could not
// hold (re-marched whole), or with ANTIALIAS an edge: a neighbour of another
// fate or another number of disk crossings (the shadow's rim, the disk's
// edges, the photon ring's images), or one whose ray swept ANTIALIAS_SWEEP
// more or less (a thinner image may lie between them).
#ifdef ANTIALIAS
const float ANTIALIAS_SWEEP = 0.5;  // rad
bool differs(float word, ivec2 texel) {
  float other = geometryWord(texel);
  return floor(other) != floor(word) || abs(fract(other) - fract(word)) * SWEEP_RANGE > ANTIALIAS_SWEEP;
}
#endif

bool needsRays(ivec2 texel) {
  if (scaledEdge(texel)) return true;
  float word = geometryWord(texel);
  if ((int(word) >> 2) > GBUFFER_CROSSINGS) return true;
#ifdef ANTIALIAS
  return differs(word, texel + ivec2(1, 0)) || differs(word, texel - ivec2(1, 0))
      || differs(word, texel + ivec2(0, 1)) || differs(word, texel - ivec2(0, 1));
#else
  return false;
#endif
}
#endif
