// The disk's texture: fractal value noise in (orbital phase, ln r), one layer
// per seed. It is a pure function of those two coordinates, so instead of
// hashing 4 lattice corners × 5 octaves per lookup the renderer bakes it once
// per disk into a periodic texture (bake.frag, when the disk's radii change)
// and the shader fetches it (DISK_TEXTURE_BAKED); the procedural path stays
// for comparison (option textures: 'procedural').

// Outside every #if: a file is pasted once, where it is first included.
#include "pack16.glsl"

#ifdef EFFECT_DISK  // none of this is compiled without a disk

// DISK_STREAK_CELLS, DISK_RING_CELLS and DISK_NOISE_OCTAVES come from src/physics/constants.js.

// The noise itself: phase in turns (period 1), lnRho = ln r.
float diskNoiseProcedural(float phase, float lnRho, int seed) {
  vec2 x = vec2(phase * DISK_STREAK_CELLS, lnRho * DISK_RING_CELLS);
  return periodicFbm(x, DISK_STREAK_CELLS, seed);
}

// `footprint`: the pixel's footprint in (phase, ln r), per pixel across (xy) and down (zw), where
// the shading pass knows it (footprint.glsl's diskFootprint); zero elsewhere: the finest level.
#ifdef DISK_TEXTURE_BAKED
uniform sampler2D uDiskNoise;
uniform vec2 uDiskNoiseRange;  // (ln r at the texture's bottom edge, 1 / its span in ln r)

#ifdef DISK_TEXTURE_MIPMAPPED
// Both layers in RG16F, mipmapped: R for seed 11, G for seed 23, averaged over the footprint.
float diskNoise(float phase, float lnRho, int seed, vec4 footprint) {
  vec2 uv = vec2(fract(phase), (lnRho - uDiskNoiseRange.x) * uDiskNoiseRange.y);
  vec2 scale = vec2(1.0, uDiskNoiseRange.y);
  vec4 t = textureGrad(uDiskNoise, uv, footprint.xy * scale, footprint.zw * scale);
  return seed == 11 ? t.r : t.g;
}
#else
// Both layers, 16 bits each (pack16.glsl): RG for seed 11, BA for seed 23 (packed bytes cannot be
// averaged, so this texture has one level and is read at it).
float diskNoise(float phase, float lnRho, int seed, vec4 footprint) {
  vec4 t = textureLod(uDiskNoise, vec2(fract(phase), (lnRho - uDiskNoiseRange.x) * uDiskNoiseRange.y), 0.0);
  return unpack16(seed == 11 ? t.rg : t.ba);
}
#endif
#else
#define diskNoise(phase, lnRho, seed, footprint) diskNoiseProcedural(phase, lnRho, seed)
#endif

#endif  // EFFECT_DISK
