// The black hole, one ray per pixel (article §4–7).
// The generated define header (src/gl/defines.js) precedes this file: the
// constants of src/physics/constants.js, the quality preset's method and step
// rule, the camera model, the output and one EFFECT_* define per switched-on effect.

out vec4 fragColor;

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
#ifdef CAMERA_MOVING
#include "motion.glsl"
#endif
#include "camera.glsl"
#include "integrator.glsl"
#include "color.glsl"
#include "redshift.glsl"
#include "disk.glsl"
#include "sky.glsl"
#include "encode.glsl"
#if !defined(EFFECT_LENSING)
#include "straight.glsl"
#elif defined(METHOD_PLANE)
#include "plane.glsl"
#else
#include "verlet.glsl"
#endif

void main() {
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
  vec3 p = uCameraPosition;
  vec3 v = cameraRay(pixel, gObserverShift);
#if !defined(EFFECT_LENSING)
  March m = marchStraight(p, v);
#elif defined(METHOD_PLANE)
  March m = marchPlane(p, v);
#else
  March m = marchVerlet(p, v);
#endif

#if defined(FATE_GUARD) && defined(EFFECT_LENSING)
  // Near bc the march's own error decides the outcome: a fate that contradicts
  // the exact capture criterion is reported as undecided, not drawn wrong.
  vec3 hv = cross(p, v);
  float h2 = dot(hv, hv);
  float r0 = length(p);
  bool fallsIn = exactFate(r0, dot(p, v) < 0.0, sqrt(h2 / (1.0 - h2 / (r0 * r0 * r0))));
  if (m.fate != FATE_UNDECIDED && (m.fate == FATE_HORIZON) != fallsIn) m.fate = FATE_UNDECIDED;
#endif

  // A ray whose state went NaN or infinite is a bug, never a silent colour:
  // the fate view marks it white (an impossible class) and the colour view magenta.
  bool broken = any(isnan(m.direction)) || any(isinf(m.direction));
#if defined(OUTPUT_FATE)
  fragColor = broken ? vec4(1.0)
    : vec4(m.fate == FATE_UNDECIDED ? 1.0 : 0.0, m.crossedDisk ? 1.0 : 0.0, m.fate == FATE_ESCAPED ? 1.0 : 0.0, 1.0);
#elif defined(OUTPUT_DIRECTION)
  fragColor = m.fate == FATE_ESCAPED ? encodeDirection(normalize(m.direction)) : vec4(0.0);
#elif defined(OUTPUT_SHIFT)
  fragColor = encodeShift(m.diskShift, m.crossedDisk);
#else
  vec3 radiance = m.radiance;
  if (m.fate == FATE_ESCAPED) radiance += m.transmittance * sky(normalize(m.direction));
  vec3 color = radiance * uExposure;
#ifdef EFFECT_TONEMAP
  color = acesTonemap(color);
#endif
  broken = broken || any(isnan(color)) || any(isinf(color));
  fragColor = broken ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(srgbEncode(clamp(color, 0.0, 1.0)), 1.0);
#endif
}
