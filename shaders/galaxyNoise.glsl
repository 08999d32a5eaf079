// The galactic band's dust: value noise on the sky's directions, two octaves.
// A pure function of the direction, so the renderer bakes it once into a cube
// map (bakeGalaxy.frag) and the sky fetches it (GALAXY_TEXTURE_BAKED); the
// procedural path stays for comparison (option textures: 'procedural').

#ifdef EFFECT_GALAXY

float galaxyDustProcedural(vec3 d) {
  return 0.6 * valueNoise3(d * 5.0, 3) + 0.4 * valueNoise3(d * 11.0, 5);
}

#ifdef GALAXY_TEXTURE_BAKED
// 16 bits in R·256 + G, as the disk's texture (diskNoise.glsl).
uniform samplerCube uGalaxyDust;

float galaxyDust(vec3 d) {
  return dot(texture(uGalaxyDust, d).rg, vec2(65280.0, 255.0) / 65535.0);
}
#else
#define galaxyDust galaxyDustProcedural
#endif

#endif  // EFFECT_GALAXY
