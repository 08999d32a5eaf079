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

float geometryWord(ivec2 texel) {
  return texelFetch(uGeometry0, clamp(texel, ivec2(0), ivec2(uResolution) - 1), 0).w;
}

int geometryCode(ivec2 texel) {
  return int(geometryWord(texel));
}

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
  float word = geometryWord(texel);
  if (int(word) / 4 > GBUFFER_CROSSINGS) return true;
#ifdef ANTIALIAS
  return differs(word, texel + ivec2(1, 0)) || differs(word, texel - ivec2(1, 0))
      || differs(word, texel + ivec2(0, 1)) || differs(word, texel - ivec2(0, 1));
#else
  return false;
#endif
}
#endif
