// The shading pass: each pixel's colour from its geometry (gbuffer.glsl), so
// that a frame where only the time or a shading option changed costs no march;
// nor one whose camera turned about the spin axis (turn.glsl): with
// GEOMETRY_TURNED (a program of its own, so that other frames pay nothing for
// it) the stored crossings are read turned; the sky's light behind each ray is
// the sky pass's (main.frag, PASS_SKY), made for the camera drawn now.
// The crossings are lit in the order the ray met them, exactly as the single
// pass lights them. Nothing here marches or looks up the sky: on a GPU that
// runs both sides of a branch (a CPU rasteriser does) code that is almost never
// taken still costs every pixel, so what needs rays is the rays pass's.

#ifdef PASS_SHADE

// The colour of one pixel's centre ray, in linear light, from its stored
// crossings. A ray with more crossings than the targets hold comes out
// unfinished here: the rays pass (rays.vert) redoes it.
vec3 shadeCentre(ivec2 texel, vec2 pixel) {
  vec4 g0 = geometry0At(texel);
  int code = int(g0.w);
  int fate = code & 3;  // code = fate + 4 × crossings ≥ 0 (gbuffer.glsl), split without a division
  int crossings = code >> 2;
  if (fate == FATE_BROKEN) return BROKEN_COLOR;
  cameraRay(pixel, gObserverShift);  // a moving camera's share of every g, as the geometry pass had it
  March m = March(fate, crossings > 0, vec3(0.0), 1.0, vec3(0.0), 0.0);
#ifdef EFFECT_DISK
  for (int i = 0; i < GBUFFER_CROSSINGS; i++) {
    if (i >= crossings) break;
    vec4 c = crossingAt(texel, i);
    vec3 point = turnAbout(vec3(c.x, 0.0, c.y));
#ifdef DISK_TEXTURE_MIPMAPPED
    gDiskFootprint = diskFootprint(texel, g0.w, i, point.xz);  // the texture averaged over the pixel’s patch of gas
#endif
    diskCrossingLight(point, turnAbout(octDecode(c.zw)), m.radiance, m.transmittance);
#ifdef DISK_TEXTURE_MIPMAPPED
    gDiskFootprint = vec4(0.0);  // a ray the rays pass marches after this one has no footprint
#endif
    // The single pass stops here, before the sky.
    if (m.transmittance < OPAQUE_TRANSMITTANCE) return finishColor(m.radiance, false);
  }
#endif
  vec3 skyLight = texelFetch(uSkyLight, texel, 0).rgb;  // the sky pass's, for this camera (turned too)
  return finishColor(m.radiance + (fate == FATE_ESCAPED ? m.transmittance * skyLight : vec3(0.0)), false);
}

#endif  // PASS_SHADE
