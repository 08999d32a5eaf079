// The black hole, one ray per pixel (article §4–7).
// The generated define header (src/gl/defines.js) precedes this file: the
// constants of src/physics/constants.js, the quality preset's method and step
// rule, the camera model, the output, one EFFECT_* define per switched-on
// effect, and which pass this program is:
//   (none)        the single pass: march and shade;
//   PASS_GEOMETRY march only, into the geometry targets (gbuffer.glsl);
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
#include "camera.glsl"
#include "integrator.glsl"
#include "color.glsl"
#include "redshift.glsl"
#include "disk.glsl"
#include "sky.glsl"
#include "encode.glsl"
#include "gbuffer.glsl"
#include "turn.glsl"
#include "crossing.glsl"
#if !defined(EFFECT_LENSING)
#include "straight.glsl"
#elif defined(KERR)
#include "kerr.glsl"
#elif defined(METHOD_PLANE)
#include "plane.glsl"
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
#ifdef GEOMETRY_TURNS
layout(location = 4) out vec4 geometry4;
#endif

void main() {
  March m = tracePixel(vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y));
  int fate = brokenMarch(m) ? FATE_BROKEN : m.fate;
  // The sky behind the ray is a function of its direction alone: looked up once here, not every frame.
  vec3 skyLight = m.fate == FATE_ESCAPED && fate != FATE_BROKEN ? sky(normalize(m.direction)) : vec3(0.0);
  geometry0 = vec4(skyLight, geometryWord(fate));
  geometry1 = gCrossings > 0 ? gCrossing[0] : vec4(0.0);
  geometry2 = gCrossings > 1 ? gCrossing[1] : vec4(0.0);
  geometry3 = gCrossings > 2 ? gCrossing[2] : vec4(0.0);
#ifdef GEOMETRY_TURNS
  // The direction too, for a camera turned about the spin axis (turn.glsl), which looks the sky up again.
  geometry4 = vec4(m.fate == FATE_ESCAPED && fate != FATE_BROKEN ? octEncode(normalize(m.direction)) : vec2(0.0), 0.0, 0.0);
#endif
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

vec3 centreColor(ivec2 texel, vec2 pixel) {
  if (geometryCode(texel) / 4 <= GBUFFER_CROSSINGS) return shadeCentre(texel, pixel);
  March m = tracePixel(pixel);
  return linearColor(m, brokenMarch(m));
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  if (!needsRays(texel)) discard;  // another pixel of the block
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
  vec3 color = centreColor(texel, pixel);
#ifdef ANTIALIAS
  // ANTIALIAS_RAYS rays on a rank-1 lattice (Fibonacci: n = F_k, generator
  // F_(k−1)): n distinct rows and n distinct columns, so an image thinner
  // than a pixel, at any angle, is met in proportion to the area it covers.
  vec3 sum = vec3(0.0);
  for (int i = 0; i < ANTIALIAS_RAYS; i++) {
    vec2 offset = vec2((float(i) + 0.5) / float(ANTIALIAS_RAYS), fract((float(i) + 0.5) * float(ANTIALIAS_GENERATOR) / float(ANTIALIAS_RAYS))) - 0.5;
    March m = tracePixel(pixel + offset);
    sum += linearColor(m, brokenMarch(m));
  }
  color = sum / float(ANTIALIAS_RAYS);
#endif
  fragColor = displayColor(color);
}

#else
out vec4 fragColor;

void main() {
  March m = tracePixel(vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y));
  bool broken = brokenMarch(m);
#if defined(OUTPUT_FATE)
  fragColor = broken ? vec4(1.0)
    : vec4(m.fate == FATE_UNDECIDED ? 1.0 : 0.0, m.crossedDisk ? 1.0 : 0.0, m.fate == FATE_ESCAPED ? 1.0 : 0.0, 1.0);
#elif defined(OUTPUT_DIRECTION)
  fragColor = m.fate == FATE_ESCAPED ? encodeDirection(normalize(m.direction)) : vec4(0.0);
#elif defined(OUTPUT_SHIFT)
  fragColor = encodeShift(m.diskShift, m.crossedDisk);
#else
  fragColor = displayColor(linearColor(m, broken));
#endif
}
#endif
