// in:   a vector stored by the geometry pass, in the frame of the camera it was marched for
// out:  the same vector for the camera drawn now, turned about the spin axis
// twin: src/physics/symmetry.js
//
// The split frame's geometry kept across a turn of the camera about +y
// (symmetry.js says when one is exact): with GEOMETRY_TURNED the shading and
// rays passes read the stored direction at infinity and disk crossings through
// this turn, uGeometryTurn = (cos Δ, sin Δ). Without it they read them as stored.

#ifdef GEOMETRY_TURNED
vec3 turnAbout(vec3 v) {
  return vec3(v.x * uGeometryTurn.x + v.z * uGeometryTurn.y, v.y, -v.x * uGeometryTurn.y + v.z * uGeometryTurn.x);
}
#else
#define turnAbout(v) (v)
#endif
