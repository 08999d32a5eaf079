// The black hole, one ray per pixel (article §4–7).
// The generated define header (src/gl/defines.js) precedes this file: the
// constants of src/physics/constants.js, the quality preset's step rule, the
// camera model and one EFFECT_* define per switched-on effect.

out vec4 fragColor;

#include "uniforms.glsl"
#include "noise.glsl"
#include "camera.glsl"
#include "integrator.glsl"
#include "color.glsl"
#include "redshift.glsl"
#include "disk.glsl"
#include "sky.glsl"
#include "encode.glsl"

const int FATE_UNDECIDED = 0;
const int FATE_HORIZON = 1;
const int FATE_ESCAPED = 2;

void main() {
  vec2 pixel = vec2(gl_FragCoord.x, uResolution.y - gl_FragCoord.y);
  vec3 p = uCameraPosition;
  vec3 v = cameraRay(pixel);
  vec3 hv = cross(p, v);
  float h2 = dot(hv, hv);  // conserved along the ray: computed once
  float r0 = length(p);
  bool inward = dot(p, v) < 0.0;

  int fate = FATE_UNDECIDED;
  bool crossedDisk = false;
  vec3 radiance = vec3(0.0);
  float transmittance = 1.0;

  // A camera beyond the escape radius goes straight to that sphere: the bending
  // left out there is below what the march ignores past it (≈ 3b³/8r⁴).
  if (r0 > ESCAPE_RADIUS) {
    float s = distanceToSphere(p, v, ESCAPE_RADIUS);
    if (s < 0.0) {
      fate = FATE_ESCAPED;
    } else {
      vec3 pn = p + v * s;
      vec3 vn = enterSphere(pn, v, h2, r0);
#ifdef EFFECT_DISK
      if (p.y != 0.0 && sign(p.y) != sign(pn.y)) {
        float rc = length(mix(p, pn, p.y / (p.y - pn.y)).xz);
        crossedDisk = crossedDisk || (rc >= uDiskInner && rc <= uDiskOuter);
      }
#endif
      p = pn;
      v = vn;
    }
  }

  for (int i = 0; i < MAX_STEPS && fate == FATE_UNDECIDED; i++) {
    float dt = stepSize(p);
    vec3 a1 = accel(p, h2);
    vec3 pn = p + v * dt + 0.5 * a1 * dt * dt;
    vec3 a2 = accel(pn, h2);
    vec3 vn = v + 0.5 * (a1 + a2) * dt;
#ifdef EFFECT_DISK
    if (p.y != 0.0 && sign(p.y) != sign(pn.y)) {
      float rc = length(mix(p, pn, p.y / (p.y - pn.y)).xz);
      crossedDisk = crossedDisk || (rc >= uDiskInner && rc <= uDiskOuter);
    }
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
    // The step as a homogeneous slab of gas: column Σ = ∫ρ ds, optical depth κΣ,
    // and the exact solution of the transfer equation across it.
    float column = diskColumn(p, pn);
    if (column > 1e-6) {
      vec3 q = nearestToPlane(p, pn);
      float sigma = diskSurfaceDensity(q) * column;
      if (sigma > 0.0) {
        float absorbed = 1.0 - exp(-DISK_OPACITY * sigma);
        radiance += transmittance * diskEmission(q, vn, 1.0) * absorbed / DISK_OPACITY;
        transmittance *= 1.0 - absorbed;
      }
    }
#endif
#endif
    p = pn;
    v = vn;
    float r = length(p);
    if (r < R_HORIZON) fate = FATE_HORIZON;
    else if (r > ESCAPE_RADIUS && dot(p, v) > 0.0) fate = FATE_ESCAPED;
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
    // Opaque gas hides whatever lies behind: the rest of the ray cannot be seen.
    if (transmittance < 0.002) break;
#endif
  }

#ifdef FATE_GUARD
  // Near bc the march's own error decides the outcome: a fate that contradicts
  // the exact capture criterion is reported as undecided, not drawn wrong.
  bool fallsIn = exactFate(r0, inward, h2 / (1.0 - h2 / (r0 * r0 * r0)));
  if (fate != FATE_UNDECIDED && (fate == FATE_HORIZON) != fallsIn) fate = FATE_UNDECIDED;
#endif

  // A ray whose state went NaN or infinite is a bug, never a silent colour:
  // the fate view marks it white (an impossible class) and the colour view magenta.
  bool broken = any(isnan(p)) || any(isinf(p)) || any(isnan(v)) || any(isinf(v));
#if defined(OUTPUT_FATE)
  fragColor = broken ? vec4(1.0)
    : vec4(fate == FATE_UNDECIDED ? 1.0 : 0.0, crossedDisk ? 1.0 : 0.0, fate == FATE_ESCAPED ? 1.0 : 0.0, 1.0);
#elif defined(OUTPUT_DIRECTION)
  fragColor = fate == FATE_ESCAPED ? encodeDirection(normalize(v)) : vec4(0.0);
#else
  if (fate == FATE_ESCAPED) radiance += transmittance * sky(normalize(v));
  vec3 color = radiance * uExposure;
#ifdef EFFECT_TONEMAP
  color = acesTonemap(color);
#endif
  broken = broken || any(isnan(color)) || any(isinf(color));
  fragColor = broken ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(srgbEncode(clamp(color, 0.0, 1.0)), 1.0);
#endif
}
