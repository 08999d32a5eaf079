// in:   a pixel (from the top-left, centres at +0.5) and the camera uniforms
// out:  the ray's direction (coordinate, or the ZAMO's local one with KERR) and the camera's factor `shift`
// twin: src/physics/camera.js
//
// Pixel → ray; twin of src/physics/camera.js. With CAMERA_STATIC the pixel
// direction is measured in a static observer's frame and its radial part is
// shrunk by √(1 − 1/r0) to give the flat-embedding direction
// (tan θ_local = √(1 − 1/r0) · tan θ_coord); otherwise it is used as is.
// With CAMERA_MOVING the pixel measures the moving camera's own frame, and is
// first aberrated into the static one; `shift` is then ν_camera/ν_static for
// this pixel's light (1 for a camera at rest). With KERR (a spinning hole)
// the pixel measures the ZAMO's frame, and its photon is set up here (kerrCamera.glsl).
// With CAMERA_RAIN (the 'fall' camera) the pixel measures the rain observer's
// frame, regular at the horizon and inside it, and rain.glsl sets the ray up.

vec3 localToCoordinate(vec3 position, vec3 n) {
  float r0 = length(position);
  vec3 rhat = position / r0;
  float nr = dot(n, rhat);
  return normalize(n + rhat * nr * (sqrt(1.0 - R_HORIZON / r0) - 1.0));
}

vec3 coordinateToLocal(vec3 position, vec3 d) {
  float r = length(position);
  vec3 rhat = position / r;
  float dr = dot(d, rhat);
  return normalize(d + rhat * dr * (inversesqrt(1.0 - R_HORIZON / r) - 1.0));
}

// (px, py) counted from the top-left corner, pixel centres at +0.5.
vec3 cameraRay(vec2 pixel, out float shift) {
  vec2 s = vec2(2.0 * pixel.x / uResolution.x - 1.0, 1.0 - 2.0 * pixel.y / uResolution.y);
  s *= uTanHalfFov * vec2(uResolution.x / uResolution.y, 1.0);
  vec3 local = normalize(uCameraForward + s.x * uCameraRight + s.y * uCameraUp);
  shift = 1.0;
#ifdef CAMERA_RAIN
  return rainRay(uCameraPosition, local, shift);  // the 'fall' camera, inside the horizon too (rain.glsl)
#endif
#ifdef CAMERA_MOVING
  local = aberrateToStatic(local, uCameraVelocity);
  shift = observerShift(local, uCameraVelocity);
#endif
#if defined(KERR)
  gKerr = kerrPhoton(local);  // the ZAMO's photon: the Kerr march and the disk's redshift read it
  return local;
#elif defined(CAMERA_STATIC)
  return localToCoordinate(uCameraPosition, local);
#else
  return local;
#endif
}
