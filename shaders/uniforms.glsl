// Per-frame inputs. Everything that changes without recompiling is a uniform;
// everything that changes the work done is a define (src/gl/program/defines.js).
uniform vec2 uResolution;        // drawing-buffer size in pixels
uniform vec3 uCameraPosition;
uniform vec3 uCameraForward;     // orthonormal camera basis
uniform vec3 uCameraRight;
uniform vec3 uCameraUp;
uniform float uTanHalfFov;       // tan(vertical fov / 2)
uniform float uPixelAngle;       // angle subtended by one pixel, rad
uniform float uExposure;
uniform float uObserverFactorInv; // 1 / √(1 − 1/r_camera): the camera sits in the well too
uniform float uDiskInner;
uniform float uDiskOuter;
uniform float uDiskHalfThickness;
uniform float uDiskTemperature;  // K at the inner edge
uniform vec2 uShearTime;         // two shear clocks (rs/c), wrapped on the CPU in double precision
uniform vec2 uShearWeight;       // their cross-fade weights
// The preset's step rule (src/physics/presets.js, stepUniforms in src/gl/frame/uniforms.js):
// uniforms, so that presets of one march share a program.
uniform float uStepFactor;
uniform int uMaxSteps;
#define STEP_FACTOR uStepFactor
#define MAX_STEPS uMaxSteps
#ifdef METHOD_PLANE
uniform float uStepFloor;        // the plane march's and the Kerr march's floor on u in the step (plane.js)
#define U_FLOOR uStepFloor
#else
uniform float uMinStep;          // the Verlet march's clamp and its step in the disk's slab (integrator.js)
uniform float uMaxStep;
uniform float uDiskStep;
#define MIN_STEP uMinStep
#define MAX_STEP uMaxStep
#define DISK_STEP uDiskStep
#endif
#if defined(PASS_GEOMETRY) || defined(GEOMETRY_SCALED)
uniform vec2 uGeometryScale;     // the geometry targets' size / the picture's: 1, or less under a memory budget (gbuffer.glsl)
#endif
#ifdef GEOMETRY_TURNED
uniform vec2 uGeometryTurn;      // (cos Δ, sin Δ): the stored geometry turned about +y for this camera (turn.glsl)
#endif
#ifdef CAMERA_MOVING
uniform vec3 uCameraVelocity;    // β of the camera, measured by the static observer there
#endif
#ifdef KERR
// A spinning hole (src/physics/kerrMarch.js, kerrCamera): a = spin·M, and the ZAMO camera there.
uniform float uKerrA;
uniform mat3 uKerrAxes;          // the ZAMO's ê_r, ê_θ, ê_φ at the camera (columns), in the renderer's axes
uniform vec4 uKerrZamo;          // ω, ϖ, α, ϖ/sin θ at the camera
uniform vec4 uKerrMetric;        // √Σ, √(ΣΔ), cos θ, 1/r at the camera (BL)
uniform vec2 uKerrLimits;        // 1/r+, and 1/r of the innermost spherical photon orbit (capture)
#endif
// ν_camera/ν_static for this pixel's light, set once per pixel by cameraRay: 1 for a
// camera at rest; a moving camera's share of every g.
float gObserverShift = 1.0;
