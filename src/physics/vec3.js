// Tiny 3-vector helpers on plain arrays, so the physics reads like its GLSL twin
// (vec3, dot, cross, normalize, length) without a dependency.

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
/** a + b·s, the shape of every integrator update. */
export const addScaled = (a, b, s) => [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a) => Math.hypot(a[0], a[1], a[2]);
/** The angle between two directions, accurate near 0 (where acos of the dot product is not). */
export const angleBetween = (a, b) => Math.atan2(length(cross(a, b)), dot(a, b));
export const mix = (a, b, t) => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

/** The unit vector along a; the zero vector stays zero, and NaN stays NaN (never silently zero). */
export function normalize(a) {
  const n = length(a);
  if (n === 0) return [0, 0, 0];
  return [a[0] / n, a[1] / n, a[2] / n];
}

/** True when every component is a finite number. */
/** v turned about ŷ by the angle of cosine c and sine s, x̂ towards −ẑ: (c x + s z, y, c z − s x). */
export const turnAboutY = ([x, y, z], c, s) => [c * x + s * z, y, c * z - s * x];

export const isFiniteVec3 = (a) =>
  Array.isArray(a) && a.length === 3 && a.every((x) => typeof x === 'number' && Number.isFinite(x));
