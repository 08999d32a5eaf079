// The black hole, one ray per pixel (article §4–7).
// The generated define header (src/gl/defines.js) precedes this file: the
// constants of src/physics/constants.js, the quality preset's method and step
// rule, the camera model, the output, one EFFECT_* define per switched-on
// effect, and which pass this program is:
//   (none)        the single pass: march and shade;
//   PASS_GEOMETRY march only, into the geometry targets (gbuffer.glsl);
//   PASS_SKY      the sky's light behind each escaped ray, from its stored
//                 direction and its neighbours' (its footprint), into the sky target;
//   PASS_SHADE    colour from those targets;
//   PASS_RAYS     the pixels that need rays of their own (rays.vert): extra
//                 rays at edges (ANTIALIAS), rays the targets could not hold.

const int FATE_UNDECIDED = 0;
const int FATE_HORIZON = 1;
const int FATE_ESCAPED = 2;

// What a march returns: its fate, whether it crossed the disk's annulus, the
// light it gathered on the way, and its direction at the end (at infinity
// for an escaped ray).
struct March {
  int fate;
  bool crossedDisk;
  vec3 radiance;
  float transmittance;
  vec3 direction;
  float diskShift;  // g at the first crossing of the disk's annulus (the 'shift' output); 0 before any
};

#include "uniforms.glsl"
#include "noise.glsl"
#include "diskNoise.glsl"
#include "galaxyNoise.glsl"
#ifdef CAMERA_MOVING
#include "motion.glsl"
#endif
#include "kerrCamera.glsl"
#ifdef CAMERA_RAIN
#include "rain.glsl"
#endif
#include "camera.glsl"
#include "integrator.glsl"
#include "color.glsl"
#include "redshift.glsl"
#include "disk.glsl"
#include "encode.glsl"
#include "gbuffer.glsl"
#include "turn.glsl"
#include "footprint.glsl"
#include "sky.glsl"
#include "crossing.glsl"
#if !defined(EFFECT_LENSING)
#include "straight.glsl"
#elif defined(KERR)
#include "kerr.glsl"
#elif defined(METHOD_PLANE)
#include "plane.glsl"
#ifdef GEOMETRY_TABLE
#include "rayTable.glsl"
#endif
#else
#include "verlet.glsl"
#endif
#include "trace.glsl"
#include "compose.glsl"
#include "shade.glsl"

#if defined(PASS_GEOMETRY)
layout(location = 0) out vec4 geometry0;
layout(location = 1) out vec4 geometry1;
layout(location = 2) out vec4 geometry2;
layout(location = 3) out vec4 geometry3;

void main() {
  // At a reduced internal scale each stored ray is the one through its texel's centre in the picture.
  vec2 at = gl_FragCoord.xy / uGeometryScale;
  March m = tracePixel(vec2(at.x, uResolution.y - at.y));
  int fate = brokenMarch(m) ? FATE_BROKEN : m.fate;
  // The direction at infinity at float32 (≤ 1e-6 rad): the sky pass finds each pixel's footprint from its neighbours'.
  geometry0 = vec4(m.fate == FATE_ESCAPED && fate != FATE_BROKEN ? octEncode(normalize(m.direction)) : vec2(0.0), 0.0, geometryWord(fate));
  geometry1 = gCrossings > 0 ? gCrossing[0] : vec4(0.0);
  geometry2 = gCrossings > 1 ? gCrossing[1] : vec4(0.0);
  geometry3 = gCrossings > 2 ? gCrossing[2] : vec4(0.0);
}

#elif defined(PASS_SKY)
out vec4 skyLight;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 g0 = geometry0At(texel);
  skyLight = vec4(0.0, 0.0, 0.0, 1.0);
  if ((int(g0.w) & 3) != FATE_ESCAPED) return;
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
  cameraRay(pixel, gObserverShift);  // the moving camera's share of the sky's g (skyShift), as the geometry pass had it
#endif
  vec3 d = turnAbout(octDecode(g0.xy));
  // Half-float range: a star's peak on a caustic may exceed it.
  skyLight.rgb = min(sky(d, skyFootprint(texel, d, g0.w), pixelSolidAngle(pixel)), vec3(60000.0));
}

#elif defined(PASS_SHADE)
out vec4 fragColor;

void main() {
  fragColor = displayColor(shadeCentre(ivec2(gl_FragCoord.xy), vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y)));
}

#elif defined(PASS_RAYS)
// The pixels rays.vert keeps: a ray the targets could not hold, marched here
// whole; with ANTIALIAS every kept pixel (an edge) is ANTIALIAS_RAYS rays
// spread over it, shaded and averaged in linear light.
out vec4 fragColor;

// The footprint the pixel's rays take: its own where it escaped (from its neighbours), else the camera's pixel.
Footprint raysFootprint(ivec2 texel, vec3 d) {
  vec4 g0 = geometry0At(texel);
  if ((int(g0.w) & 3) != FATE_ESCAPED) return roundFootprint(d);
  vec3 stored = turnAbout(octDecode(g0.xy));
  return skyFootprint(texel, stored, g0.w);
}

// A kept pixel without ANTIALIAS is one the targets could not hold (needsRays): marched whole.
vec3 centreColor(ivec2 texel, vec2 pixel) {
  March m = tracePixel(pixel);
  return linearColor(m, brokenMarch(m), raysFootprint(texel, normalize(m.direction)), pixelSolidAngle(pixel));
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  if (!needsRays(texel)) discard;  // another pixel of the block
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
#ifdef ANTIALIAS
  float omega = pixelSolidAngle(pixel);
  // ANTIALIAS_RAYS rays on a rank-1 lattice (Fibonacci: n = F_k, generator
  // F_(k−1)): n distinct rows and n distinct columns, so an image thinner
  // than a pixel, at any angle, is met in proportion to the area it covers.
  vec3 sum = vec3(0.0);
  for (int i = 0; i < ANTIALIAS_RAYS; i++) {
    vec2 offset = vec2((float(i) + 0.5) / float(ANTIALIAS_RAYS), fract((float(i) + 0.5) * float(ANTIALIAS_GENERATOR) / float(ANTIALIAS_RAYS))) - 0.5;
    March m = tracePixel(pixel + offset);
    sum += linearColor(m, brokenMarch(m), raysFootprint(texel, normalize(m.direction)), omega);
  }
  vec3 color = sum / float(ANTIALIAS_RAYS);
#else
  vec3 color = centreColor(texel, pixel);
#endif
  fragColor = displayColor(color);
}

#else
out vec4 fragColor;

#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION) && !defined(OUTPUT_SHIFT)
// The footprint's axes the quad's derivatives could not give, from the march itself: along each
// such axis (in window axes, as dFdx and dFdy are) the ray a pixel one way, one-sided, or the ray
// a pixel the other way where that one did not escape. All through one call of tracePixel: a
// compiler that inlines every call (SwiftShader's does) then holds two marches, not five.
void marchedAxes(vec2 pixel, vec3 d, inout vec3 ddx, inout bool sameX, inout vec3 ddy, inout bool sameY) {
  for (int k = 0; k < 4; k++) {
    bool alongX = k < 2;
    if (alongX ? sameX : sameY) continue;  // this axis is known: from the quad, or a ray before
    float way = (k & 1) == 0 ? 1.0 : -1.0;
    vec2 towards = way * (alongX ? vec2(1.0, 0.0) : vec2(0.0, -1.0));  // pixel coordinates run down
    March side = tracePixel(pixel + towards);
    if (side.fate != FATE_ESCAPED || brokenMarch(side)) continue;
    vec3 axis = way * (normalize(side.direction) - d);
    if (alongX) {
      ddx = axis;
      sameX = true;
    } else {
      ddy = axis;
      sameY = true;
    }
  }
}
#endif

void main() {
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
  March m = tracePixel(pixel);
  bool broken = brokenMarch(m);
#if defined(OUTPUT_FATE)
  fragColor = broken ? vec4(1.0)
    : vec4(m.fate == FATE_UNDECIDED ? 1.0 : 0.0, m.crossedDisk ? 1.0 : 0.0, m.fate == FATE_ESCAPED ? 1.0 : 0.0, 1.0);
#elif defined(OUTPUT_DIRECTION)
  fragColor = m.fate == FATE_ESCAPED ? encodeDirection(normalize(m.direction)) : vec4(0.0);
#elif defined(OUTPUT_SHIFT)
  fragColor = encodeShift(m.diskShift, m.crossedDisk);
#else
  // One pass sees its neighbours only through the 2×2 quad's derivatives, which cannot skip a
  // neighbour of another fate: where the quad's neighbour has another, an escaped ray takes that
  // axis from the march itself, a ray a pixel to either side (footprint.glsl's rule).
  vec3 d = normalize(m.direction);
  vec3 ddx = dFdx(d);
  vec3 ddy = dFdy(d);
  bool sameX = dFdx(float(m.fate)) == 0.0 && !any(isnan(ddx));
  bool sameY = dFdy(float(m.fate)) == 0.0 && !any(isnan(ddy));
  if (m.fate == FATE_ESCAPED && (!sameX || !sameY)) {
    float shift = gObserverShift;  // the extra rays set the camera's per-pixel state: this pixel's is kept
#ifdef KERR
    KerrPhoton photon = gKerr;
#endif
    marchedAxes(pixel, d, ddx, sameX, ddy, sameY);
    gObserverShift = shift;
#ifdef KERR
    gKerr = photon;
#endif
  }
  fragColor = displayColor(linearColor(m, broken, completeFootprint(d, ddx, sameX, ddy, sameY), pixelSolidAngle(pixel)));
#endif
}
#endif
