// Bakes the galactic band's dust (galaxyNoise.glsl) into one face of its cube
// map: each fragment is a texel, its direction the face's at the texel's
// centre (the cube-map convention of OpenGL ES 3.0, table 3.21), the value
// packed 16-bit into RGBA8 as the disk's texture is.
#undef GALAXY_TEXTURE_BAKED

out vec4 fragColor;

#include "noise.glsl"
#include "pack16.glsl"
#include "galaxyNoise.glsl"

uniform float uBakeSize;  // texels across a face
uniform int uFace;        // 0…5: +x, −x, +y, −y, +z, −z

vec3 faceDirection(int face, vec2 st) {
  float sc = 2.0 * st.x - 1.0;
  float tc = 2.0 * st.y - 1.0;
  if (face == 0) return vec3(1.0, -tc, -sc);
  if (face == 1) return vec3(-1.0, -tc, sc);
  if (face == 2) return vec3(sc, 1.0, tc);
  if (face == 3) return vec3(sc, -1.0, -tc);
  if (face == 4) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

void main() {
  vec3 d = normalize(faceDirection(uFace, gl_FragCoord.xy / uBakeSize));
  fragColor = vec4(pack16(galaxyDustProcedural(d)), 0.0, 1.0);
}
