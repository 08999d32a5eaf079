// The numbers behind the spinning shadow's figure: Bardeen's critical curve
// (src/physics/kerr.js), the shadow's edge seen from far away, for a few
// spins and for the reader's, at one inclination; and what the figure's
// caption and the article quote of it: the curve's centre and its width.

import { criticalCurve } from '../src/physics/kerr.js';

export const REFERENCE_SPINS = [0, 0.5, 0.9, 0.998];
const POINTS = 160;

/** The edge as screen points { alpha, beta } (rs; α right, β up), closed, and its centre's shift and width. */
export function shadowEdge(spin, inclinationDegrees) {
  const theta = (Math.min(90, Math.max(1, inclinationDegrees)) * Math.PI) / 180;
  const points = criticalCurve(spin, theta, POINTS).map(({ alpha, beta }) => ({ alpha, beta }));
  const alphas = points.map((p) => p.alpha);
  const [left, right] = [Math.min(...alphas), Math.max(...alphas)];
  return { spin, points: [...points, points[0]], shift: (left + right) / 2, width: right - left, left, right };
}

/** The figure's curves: the reference spins and the reader's, at one inclination. */
export function shadowEdges(spin, inclinationDegrees) {
  return { references: REFERENCE_SPINS.map((s) => shadowEdge(s, inclinationDegrees)), current: shadowEdge(spin, inclinationDegrees) };
}
