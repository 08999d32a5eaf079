// A frame's stars measured as light: each pixel's linear luminance (the tonemap off, the sRGB
// encoding undone) and the light, centroid and compactness of the image round a point.

export const srgbDecode = (byte) => {
  const x = byte / 255;
  return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
};
/** The image's linear luminance per pixel (tonemap off: the sRGB encoding undone). */
export function luminance(image) {
  const out = new Float64Array(image.width * image.height);
  for (let i = 0; i < out.length; i++) out[i] = 0.2126 * srgbDecode(image.data[4 * i]) + 0.7152 * srgbDecode(image.data[4 * i + 1]) + 0.0722 * srgbDecode(image.data[4 * i + 2]);
  return out;
}
/** { total, x, y, peak, near } of the light within `radius` px of (cx, cy): its sum, centroid (pixel centres at +0.5), brightest pixel, and the share within 2 px of that pixel. */
export function spot(lum, width, cx, cy, radius) {
  let total = 0;
  let sx = 0;
  let sy = 0;
  let peak = { value: -1, x: 0, y: 0 };
  const height = lum.length / width;
  for (let y = Math.max(0, Math.floor(cy - radius)); y <= Math.min(height - 1, Math.ceil(cy + radius)); y++) {
    for (let x = Math.max(0, Math.floor(cx - radius)); x <= Math.min(width - 1, Math.ceil(cx + radius)); x++) {
      if ((x + 0.5 - cx) ** 2 + (y + 0.5 - cy) ** 2 > radius * radius) continue;
      const v = lum[y * width + x];
      total += v;
      sx += v * (x + 0.5);
      sy += v * (y + 0.5);
      if (v > peak.value) peak = { value: v, x, y };
    }
  }
  let near = 0;
  for (let y = peak.y - 2; y <= peak.y + 2; y++) for (let x = peak.x - 2; x <= peak.x + 2; x++) if ((x - peak.x) ** 2 + (y - peak.y) ** 2 <= 4) near += lum[y * width + x] ?? 0;
  return { total, x: sx / total, y: sy / total, peak, near: near / total };
}

