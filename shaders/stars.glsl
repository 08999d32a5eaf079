// in:   a direction at infinity and its pixel's footprint (footprint.glsl)
// out:  the stars' light in that pixel
// twin: src/physics/footprint.js (starPoints, pointShare), src/physics/starIndex.js (starCell, cellListRow, starsNear)
//
// Stars are points (article §8): each star of the pixel's index cell within
// the point spread's reach adds its flux there, at its offset in pixels
// q = J⁻¹ (s − d), times μ = Ω_pixel / |det J|, so that its image is a point
// of the right total brightness however the lens stretches the sky. The stars
// come from uStarRecords (direction, and u on the cell's face), listed by cube
// cell in uStarCells (src/physics/starIndex.js), each cell's list in rows by v
// and each row sorted by u, so a pixel reads only the rows its footprint's
// band of v meets, and in each only the band of u it spans;
// their light from uStarColour (flux × colour, as a camera at rest sees it)
// or, for a moving camera whose shift moves each star's colour, uStarLight
// (flux, temperature), for the stars it holds. A
// footprint too large for the cells' lists (deep at the shadow's edge) takes
// the stars' mean light instead: uStarDensity, a mipmapped cube map of their
// radiance, averaged over the footprint by textureGrad, so light is kept.

#ifdef EFFECT_STARS
uniform highp sampler2D uStarCells;    // R32F: per cell its STAR_CELL_ROWS rows' first records and the end of its last, (STAR_CELL_ROWS + 1) × STAR_CELLS across, 6 × STAR_CELLS down
uniform highp sampler2D uStarRecords;  // RGBA32F, STAR_TEXTURE_WIDTH across: direction, and u on the cell's face (each row's sorted by it)
uniform highp sampler2D uStarLight;    // RG32F, the same layout: flux, temperature
uniform highp sampler2D uStarColour;   // RGB32F, the same layout: flux × planckChromaticity(temperature)
uniform mediump samplerCube uStarDensity;  // RGBA16F: radiance × STAR_DENSITY_SCALE, and a: that times T / 10⁴ K

// The cell of d (twin: starCell): the cube face it points through, and its coordinates there.
ivec2 starCellTexel(vec3 d, out vec2 uv) {
  vec3 a = abs(d);
  int axis = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
  float major = axis == 0 ? d.x : axis == 1 ? d.y : d.z;
  uv = (axis == 0 ? d.yz : axis == 1 ? d.zx : d.xy) / abs(major);
  int face = 2 * axis + (major < 0.0 ? 1 : 0);
  ivec2 cell = clamp(ivec2(floor((uv + 1.0) * 0.5 * STAR_CELLS)), ivec2(0), ivec2(int(STAR_CELLS) - 1));
  return ivec2(cell.x, face * int(STAR_CELLS) + cell.y);
}

// The row of cell row `cellRow`'s list that v falls in, clamped to the list's rows (twin: cellListRow).
int cellListRow(int cellRow, float v) {
  float bottom = -1.0 + 2.0 * float(cellRow) / STAR_CELLS - STAR_MARGIN;
  return clamp(int(floor((v - bottom) / STAR_ROW_HEIGHT)), 0, STAR_CELL_ROWS - 1);
}

float footprintRadius(Footprint f) {
  return POINT_SPREAD_REACH * POINT_SPREAD_SIGMA * sqrt(dot(f.dx, f.dx) + dot(f.dy, f.dy));
}

ivec2 recordTexel(int k) {
  return ivec2(k & (STAR_TEXTURE_WIDTH - 1), k >> STAR_TEXTURE_SHIFT);  // k ≥ 0: no division, which a CPU rasteriser pays in full per lane
}

// `band`: the half-width in u and v on the face that the footprint reaches (twin: footprintBand).
vec3 starPoints(vec3 d, Footprint f, float pixelOmega, float g, ivec2 cellTexel, float radius, vec2 uv, float band) {
  vec3 e1 = tangentAxis(d);
  vec3 e2 = cross(d, e1);
  mat2 J = mat2(dot(e1, f.dx), dot(e2, f.dx), dot(e1, f.dy), dot(e2, f.dy));  // columns: the pixel's two axes
  float det = determinant(J);
  mat2 toPixels = inverse(J);
  float sigma2 = POINT_SPREAD_SIGMA * POINT_SPREAD_SIGMA;
  float reach2 = POINT_SPREAD_REACH * POINT_SPREAD_REACH * sigma2;
  vec3 sum = vec3(0.0);
  int cellRow = cellTexel.y & (int(STAR_CELLS) - 1);  // STAR_CELLS is a power of two: the row within the face
  ivec2 bounds = ivec2(cellTexel.x * (STAR_CELL_ROWS + 1), cellTexel.y);
  // The rows the band of v meets (one, mostly); in each, the band of u.
  for (int row = cellListRow(cellRow, uv.y - band); row <= cellListRow(cellRow, uv.y + band); row++) {
    int end = int(texelFetch(uStarCells, bounds + ivec2(row + 1, 0), 0).r);
    // The first record of the band: a binary search on the row's sorted u (at most 2^16 records a row).
    int lo = int(texelFetch(uStarCells, bounds + ivec2(row, 0), 0).r);
    int hi = end;
    for (int i = 0; i < 16; i++) {
      if (lo >= hi) break;
      int mid = (lo + hi) >> 1;
      if (texelFetch(uStarRecords, recordTexel(mid), 0).w < uv.x - band) lo = mid + 1;
      else hi = mid;
    }
    for (int k = lo; k < end; k++) {
      vec4 star = texelFetch(uStarRecords, recordTexel(k), 0);
      if (star.w > uv.x + band) break;
      vec3 t = star.xyz - d;
      if (dot(star.xyz, d) <= 0.0 || dot(t, t) > radius * radius) continue;
      vec2 q = toPixels * vec2(dot(e1, t), dot(e2, t));
      float q2 = dot(q, q);
      if (q2 > reach2) continue;
#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
      vec2 light = texelFetch(uStarLight, recordTexel(k), 0).xy;
      vec3 colour = light.x * planckChromaticity(g * light.y);
#else
      vec3 colour = texelFetch(uStarColour, recordTexel(k), 0).rgb;  // g = 1: made once, on the CPU
#endif
      sum += colour * exp(-0.5 * q2 / sigma2);
    }
  }
  return sum * skyBrightness(g) * POINT_SPREAD_PEAK * pixelOmega / abs(det);
}

// The stars' mean light over the footprint, as the pixel's share of it (radiance × Ω_pixel). Near the
// shadow a footprint is long (the sky squeezed radially) and narrow: a mip level chosen by its length
// would blur each star across its width, into an arc, so it is sampled along its length at the level
// of its width (at most STAR_DENSITY_TAPS samples).
const int STAR_DENSITY_TAPS = 8;
vec3 starDensity(vec3 d, Footprint f, float pixelOmega, float g) {
  bool xLonger = dot(f.dx, f.dx) >= dot(f.dy, f.dy);
  vec3 major = xLonger ? f.dx : f.dy;
  vec3 other = xLonger ? f.dy : f.dx;
  vec3 minor = other - major * dot(other, major) / max(dot(major, major), 1e-30);
  float ratio = length(major) / max(length(minor), 1e-9);
  int taps = int(clamp(ceil(ratio), 1.0, float(STAR_DENSITY_TAPS)));
  vec3 across = taps == 1 ? major : minor;
  vec4 density = vec4(0.0);
  for (int i = 0; i < STAR_DENSITY_TAPS; i++) {
    if (i >= taps) break;
    vec3 p = d + major * ((float(i) + 0.5) / float(taps) - 0.5);
    density += textureGrad(uStarDensity, p, across, major / float(taps));
  }
  density /= float(taps) * STAR_DENSITY_SCALE;
  vec3 light = density.rgb;
#if defined(EFFECT_SKY_SHIFT) && defined(CAMERA_MOVING)
  // Their light-weighted mean temperature, moved to g·T as each star's is.
  float luminance = dot(light, vec3(0.2126, 0.7152, 0.0722));
  float temperature = luminance > 0.0 ? 1e4 * density.a / luminance : 6000.0;
  light *= planckChromaticity(g * temperature) / max(planckChromaticity(temperature), vec3(1e-6)) * skyBrightness(g);
#endif
  return light * pixelOmega;
}

vec3 starLight(vec3 d, Footprint f, float pixelOmega) {
  float g = SKY_G;
  vec2 uv;
  ivec2 cellTexel = starCellTexel(d, uv);
  float radius = footprintRadius(f);
  // How far the cells' lists reach for this footprint (twin: footprintReach): the gnomonic map
  // stretches angles by at most 1 + u² + v² on the face, 10% spare for the curvature.
  float reach = 1.1 * radius * (1.0 + dot(uv, uv)) / STAR_MARGIN;
  float points = 1.0 - smoothstep(0.5, 1.0, reach);
  vec3 light = vec3(0.0);
  if (points > 0.0) light += points * starPoints(d, f, pixelOmega, g, cellTexel, radius, uv, reach * STAR_MARGIN);
  if (points < 1.0) light += (1.0 - points) * starDensity(d, f, pixelOmega, g);
  return light;
}
#endif
