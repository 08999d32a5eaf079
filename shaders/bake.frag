// Bakes the disk's noise (diskNoise.glsl) into its texture: one texel per
// fragment, at the texel's centre, both layers as they are into RG16F (with
// DISK_TEXTURE_MIPMAPPED: the renderer then makes its mip levels) or packed
// 16-bit into RGBA8. The define header is the scene's; DISK_TEXTURE_BAKED is
// removed so that the procedural noise is what is evaluated.
#undef DISK_TEXTURE_BAKED

out vec4 fragColor;

#include "noise.glsl"
#include "pack16.glsl"
#include "diskNoise.glsl"

uniform vec2 uBakeSize;       // texels across (phase) and up (ln r)
uniform vec2 uDiskNoiseBake;  // (ln r at the bottom edge, span in ln r)

void main() {
  vec2 t = gl_FragCoord.xy / uBakeSize;  // texel centres: (i + 0.5) / size
  float lnRho = uDiskNoiseBake.x + t.y * uDiskNoiseBake.y;
#ifdef DISK_TEXTURE_MIPMAPPED
  fragColor = vec4(diskNoiseProcedural(t.x, lnRho, 11), diskNoiseProcedural(t.x, lnRho, 23), 0.0, 1.0);
#else
  fragColor = vec4(pack16(diskNoiseProcedural(t.x, lnRho, 11)), pack16(diskNoiseProcedural(t.x, lnRho, 23)));
#endif
}
