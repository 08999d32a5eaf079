// The rays pass's points: one vertex per RAYS_BLOCK × RAYS_BLOCK block of
// pixels, kept (a point covering the block) only where needsRays says that a
// pixel of it must be redone, and sent outside the clip volume, so never
// shaded, everywhere else; main.frag's PASS_RAYS discards the block's other
// pixels. Thus extra rays cost only where the image needs them, on any GPU
// and on a CPU rasteriser alike (where even a branch never taken costs every
// pixel). The scene's define header (with PASS_RAYS and RAYS_BLOCK) precedes it.

#include "uniforms.glsl"
#include "gbuffer.glsl"

void main() {
  ivec2 size = ivec2(uResolution);
  int across = (size.x + RAYS_BLOCK - 1) / RAYS_BLOCK;
  ivec2 block = ivec2(gl_VertexID % across, gl_VertexID / across) * RAYS_BLOCK;
  bool keep = false;
  for (int j = 0; j < RAYS_BLOCK; j++) {
    for (int i = 0; i < RAYS_BLOCK; i++) {
      ivec2 texel = block + ivec2(i, j);
      keep = keep || (texel.x < size.x && texel.y < size.y && needsRays(texel));
    }
  }
  // The block's centre, kept inside the view so that a block cut by its edge still draws.
  vec2 centre = min(vec2(block) + 0.5 * float(RAYS_BLOCK), uResolution - 0.5);
  gl_Position = keep ? vec4(centre / uResolution * 2.0 - 1.0, 0.0, 1.0) : vec4(-4.0, -4.0, 0.0, 1.0);
  gl_PointSize = float(RAYS_BLOCK);
}
