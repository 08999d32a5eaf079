// Integer hashing and value noise. Integer hashes give the same bits on every
// GPU and on SwiftShader, so golden images stay stable.

uvec3 pcg3d(uvec3 v) {
  // Jarzynski & Olano, "Hash Functions for GPU Rendering", JCGT 2020.
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z; v.y += v.z * v.x; v.z += v.x * v.y;
  return v;
}

vec3 hash3(ivec3 cell) {
  return vec3(pcg3d(uvec3(cell))) * (1.0 / 4294967296.0);
}

float hash1(ivec3 cell) {
  return hash3(cell).x;
}

#ifdef EFFECT_DISK
// Value noise on a lattice that repeats every `period` cells along x, so the
// disk texture closes on itself around the hole.
float periodicNoise(vec2 x, float period, int seed) {
  vec2 i = floor(x);
  vec2 f = x - i;
  vec2 u = f * f * (3.0 - 2.0 * f);
  int x0 = int(mod(i.x, period));
  int x1 = int(mod(i.x + 1.0, period));
  int y0 = int(i.y);
  float a = hash1(ivec3(x0, y0, seed));
  float b = hash1(ivec3(x1, y0, seed));
  float c = hash1(ivec3(x0, y0 + 1, seed));
  float d = hash1(ivec3(x1, y0 + 1, seed));
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

float periodicFbm(vec2 x, float period, int seed) {
  float sum = 0.0;
  float amplitude = 0.5;
  for (int octave = 0; octave < DISK_NOISE_OCTAVES; octave++) {
    sum += amplitude * periodicNoise(x, period, seed + octave);
    x *= 2.0;
    period *= 2.0;
    amplitude *= 0.5;
  }
  return sum / (1.0 - exp2(-float(DISK_NOISE_OCTAVES)));  // Σ 0.5^k for k = 1..octaves: normalised to [0, 1]
}
#endif

#ifdef EFFECT_GALAXY
float valueNoise3(vec3 x, int seed) {
  vec3 i = floor(x);
  vec3 f = x - i;
  vec3 u = f * f * (3.0 - 2.0 * f);
  ivec3 c = ivec3(i) + ivec3(0, 0, seed * 7919);
  float n000 = hash1(c);
  float n100 = hash1(c + ivec3(1, 0, 0));
  float n010 = hash1(c + ivec3(0, 1, 0));
  float n110 = hash1(c + ivec3(1, 1, 0));
  float n001 = hash1(c + ivec3(0, 0, 1));
  float n101 = hash1(c + ivec3(1, 0, 1));
  float n011 = hash1(c + ivec3(0, 1, 1));
  float n111 = hash1(c + ivec3(1, 1, 1));
  return mix(mix(mix(n000, n100, u.x), mix(n010, n110, u.x), u.y),
             mix(mix(n001, n101, u.x), mix(n011, n111, u.x), u.y), u.z);
}
#endif
