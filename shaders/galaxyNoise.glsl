// The galactic band's dust: value noise on the sky's directions, two octaves.
// A pure function of the direction, so the renderer bakes it once into a cube
// map (bakeGalaxy.frag) and the sky fetches it (GALAXY_TEXTURE_BAKED); the
// procedural path stays for comparison (option textures: 'procedural').

// Outside every #if: a file is pasted once, where it is first included.
#include "pack16.glsl"

#ifdef EFFECT_GALAXY

float galaxyDustProcedural(vec3 d) {
  return 0.6 * valueNoise3(d * 5.0, 3) + 0.4 * valueNoise3(d * 11.0, 5);
}

#ifdef GALAXY_TEXTURE_BAKED
uniform samplerCube uGalaxyDust;  // 16 bits in RG (pack16.glsl)

float galaxyDust(vec3 d) {
  return unpack16(texture(uGalaxyDust, d).rg);
}
#else
#define galaxyDust galaxyDustProcedural
#endif

#endif  // EFFECT_GALAXY
