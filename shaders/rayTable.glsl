// in:   the camera's position and a ray's coordinate direction; the camera radius's ray table (uRayTable)
// out:  a March, as marchPlane's: fate, the disk's crossings landed on (crossing.glsl), the direction at infinity
// twin: lookupRay in src/physics/rayTable.js
//
// With GEOMETRY_TABLE the geometry pass takes a Schwarzschild ray from the
// table of every path at the camera's radius (built on the CPU by
// buildRayTable, keyed by the ray's angle from the radial), not from its own
// march: the path's sweep to its end, and (u, w) at each crossing of the disk's
// plane, interpolated across the four rows about the ray (cubic Lagrange in
// the key) and along each row at the same fraction of its sweep (cubic Hermite,
// w' = (3/2)u² − u). A ray the table leaves (within TABLE_GUARD of the critical
// angle, or TABLE_RADIAL of a radius) is marched, so every ray gets the march's
// accuracy or the table's, which is at least as good (tests/unit/ray-table.test.js).

uniform highp sampler2D uRayTable;  // RG32F: TABLE_WIDTH × 2·TABLE_ROWS (rayTable.js's layout)
uniform vec4 uRayTableKeys;         // cos ψc, sin ψc (in float64 on the CPU), the first key of each side
uniform vec2 uRayTableStep;         // the key's step per row on each side

// twin: tableKey (Q = 2 tan(q/2), P = 2 tan(p/2))
float tableKey(float Q, float P) {
  return log(1.0 + Q / TABLE_BETA) - log(1.0 + P / TABLE_RADIAL);
}

// 2 tan(a/2) of the angle a ∈ [0, π] of this sine and cosine, each way round where it keeps its digits (twin: halfTangent).
float halfTangent(float sine, float cosine) {
  return cosine >= 0.0 ? 2.0 * sine / (1.0 + cosine) : 2.0 * (1.0 - cosine) / sine;
}

// (u, w) of table row `row` at the fraction `tau` of its sweep `sweep` (twin: rowState).
vec2 tableRowState(int row, float sweep, float tau) {
  float spacing = sweep / float(TABLE_COLUMNS - 1);
  float x = tau * float(TABLE_COLUMNS - 1);
  int c = min(int(x), TABLE_COLUMNS - 2);
  float f = x - float(c);
  vec2 a = texelFetch(uRayTable, ivec2(1 + c, row), 0).xy;
  vec2 b = texelFetch(uRayTable, ivec2(2 + c, row), 0).xy;
  float h00 = (1.0 + 2.0 * f) * (1.0 - f) * (1.0 - f);
  float h10 = f * (1.0 - f) * (1.0 - f);
  float h01 = f * f * (3.0 - 2.0 * f);
  float h11 = f * f * (f - 1.0);
  return vec2(h00 * a.x + h10 * spacing * a.y + h01 * b.x + h11 * spacing * b.y,
              h00 * a.y + h10 * spacing * (1.5 * a.x * a.x - a.x) + h01 * b.y + h11 * spacing * (1.5 * b.x * b.x - b.x));
}

March marchTable(vec3 origin, vec3 direction) {
  float r0 = length(origin);
  vec3 e1 = origin / r0;
  vec3 d = normalize(direction);
  float vr = dot(d, e1);
  vec3 t = d - vr * e1;
  float s = length(t);
  // ψ − ψc without the cancellation of the difference: its sine and cosine, the direction turned back by ψc
  // (given in float64). The key takes half-angle tangents, no arctangent: GLSL's atan need only be good to
  // 4096 ulp, a thousand times what the rows near ψc need (keyed by atan, SwiftShader's put crossings 0.1 rs off).
  float sinDelta = s * uRayTableKeys.x - vr * uRayTableKeys.y;
  float cosDelta = vr * uRayTableKeys.x + s * uRayTableKeys.y;
  int side = sinDelta < 0.0 ? 0 : 1;
  float Q = halfTangent(abs(sinDelta), cosDelta);
  float P = halfTangent(s, side == 0 ? vr : -vr);  // from the radius on this side: ψ, or π − ψ
  if (Q < TABLE_GUARD || P < TABLE_RADIAL) return marchPlane(origin, direction);
  // The four rows about the ray and its Lagrange weights there (twin: tableStencil).
  float key = (tableKey(Q, P) - (side == 0 ? uRayTableKeys.z : uRayTableKeys.w)) / (side == 0 ? uRayTableStep.x : uRayTableStep.y);
  int first = clamp(int(floor(key)) - 1, 0, TABLE_ROWS - 4);
  float x = key - float(first);
  vec4 weights = vec4(-(x - 1.0) * (x - 2.0) * (x - 3.0) / 6.0, x * (x - 2.0) * (x - 3.0) / 2.0, -x * (x - 1.0) * (x - 3.0) / 2.0, x * (x - 1.0) * (x - 2.0) / 6.0);
  int row = side * TABLE_ROWS + first;
  vec4 sweeps = vec4(texelFetch(uRayTable, ivec2(0, row), 0).x, texelFetch(uRayTable, ivec2(0, row + 1), 0).x,
                     texelFetch(uRayTable, ivec2(0, row + 2), 0).x, texelFetch(uRayTable, ivec2(0, row + 3), 0).x);
  float sweep = dot(weights, sweeps);
  vec3 e2 = t / s;
  March m = March(side == 0 ? FATE_ESCAPED : FATE_HORIZON, false, vec3(0.0), 1.0, d, 0.0);
#ifdef EFFECT_DISK
  vec2 crossings = firstCrossing(e1, e2, 0.0);
  // At most five crossings of y = 0 before a served ray's end: its rows sweep less than 5π (4π at every
  // radius from 1.02 to 1000 and every plane preset: tests/unit/ray-table.test.js).
  for (int i = 0; i < 6; i++) {
    float phi = crossings.x + (crossings.y + float(i)) * 3.141592653589793;
    if (phi >= sweep) break;
    float tau = phi / sweep;
    vec2 state = weights.x * tableRowState(row, sweeps.x, tau) + weights.y * tableRowState(row + 1, sweeps.y, tau)
               + weights.z * tableRowState(row + 2, sweeps.z, tau) + weights.w * tableRowState(row + 3, sweeps.w, tau);
    float r = 1.0 / state.x;
    if (r >= uDiskInner && r <= uDiskOuter) {
      m.crossedDisk = true;
#if !defined(OUTPUT_FATE) && !defined(OUTPUT_DIRECTION)
      vec3 er = cos(phi) * e1 + sin(phi) * e2;
      vec3 ephi = cos(phi) * e2 - sin(phi) * e1;
      vec3 n = normalize(-state.y * er + state.x * ephi);
      if (diskCrossing(vec3(er.x * r, 0.0, er.z * r), n, m)) {
        // The targets are full: the march stops here too, its fate undecided (the rays pass redoes it).
        m.fate = FATE_UNDECIDED;
        gSweep = phi;
        return m;
      }
#endif
    }
  }
#endif
  gSweep = sweep;
  if (side == 0) m.direction = cos(sweep) * e1 + sin(sweep) * e2;
  return m;
}
