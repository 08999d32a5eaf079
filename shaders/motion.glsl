// in:   a pixel's direction in the moving camera's frame, its velocity β
// out:  the direction in the static (or ZAMO) frame, and the camera's factor γ(1 + β·n̂)
// twin: src/physics/motion.js
//
// A camera that moves; twin of src/physics/motion.js. Its pixels measure
// directions in its own frame: aberrateToStatic carries each into the static
// observer's frame by relativistic velocity addition on the photon's direction
// k' = −n', and observerShift = γ(1 + β·n̂) is the camera's own factor in
// every g. Compiled only with CAMERA_MOVING.

vec3 aberrateToStatic(vec3 n, vec3 velocity) {
  float beta = length(velocity);
  vec3 b = velocity / beta;
  vec3 k = -n;
  float kb = dot(k, b);
  float gamma = inversesqrt(1.0 - beta * beta);
  float denominator = 1.0 + beta * kb;
  vec3 kStatic = (k - kb * b) / (gamma * denominator) + b * ((kb + beta) / denominator);
  return -normalize(kStatic);
}

float observerShift(vec3 n, vec3 velocity) {
  return (1.0 + dot(velocity, n)) * inversesqrt(1.0 - dot(velocity, velocity));
}
