// A value in [0, 1] as 16 bits in two bytes (hi·256 + lo): what the baked
// textures store, in RGBA8 because that is renderable and filterable
// everywhere. The decoding is linear, so bilinear filtering of the bytes
// filters the value.

vec2 pack16(float v) {
  float q = floor(clamp(v, 0.0, 1.0) * 65535.0 + 0.5);
  return vec2(floor(q / 256.0), mod(q, 256.0)) / 255.0;
}

float unpack16(vec2 bytes) {
  return dot(bytes, vec2(65280.0, 255.0) / 65535.0);
}
