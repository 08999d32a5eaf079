// in:   the camera a frame's rays were marched for and the camera of the frame to draw
// out:  the turn about the spin axis (+y) that takes the one to the other, or null; vectors turned by it
// twin: shaders/turn.glsl
//
// Both holes are symmetric about their spin axis: when a camera's position,
// basis and velocity are all another's turned by an angle Δ about +y, each of
// its rays is the other's ray turned by Δ, its direction at infinity and its
// disk crossings with it. The split frame then keeps its marched geometry and
// turns what it reads (a reader's orbit drag in azimuth; an orbiting camera in
// the disk's plane): exact, for Schwarzschild and Kerr alike. A velocity that
// does not turn with the camera breaks the symmetry: no turn, march again.

import { cross, dot, length, turnAboutY } from './vec3.js';

/** v turned about +y by `turn` (its cosine and sine). */
export const turnAbout = (v, { cos, sin }) => turnAboutY(v, cos, sin);

/** No turn. */
export const NO_TURN = Object.freeze({ angle: 0, cos: 1, sin: 0 });

/** The angle about +y from a to b, measured in the plane y = 0; null where either has no part there. */
function azimuthBetween(a, b, floor) {
  const pa = [a[0], 0, a[2]];
  const pb = [b[0], 0, b[2]];
  if (length(pa) < floor || length(pb) < floor) return null;
  return Math.atan2(cross(pa, pb)[1], dot(pa, pb));
}

/**
 * The turn about +y that takes camera `from` to camera `to` (each
 * { position, basis: { forward, right, up }, velocity }), or null when none
 * does to `tolerance` (relative, per component): { angle, cos, sin }.
 */
export function axialTurn(from, to, tolerance = 1e-9) {
  const scale = Math.max(1, length(from.position));
  // The angle from whichever vector has a part off the axis: the position, else the view.
  const angle = azimuthBetween(from.position, to.position, 1e-6 * scale) ?? azimuthBetween(from.basis.forward, to.basis.forward, 1e-6) ?? azimuthBetween(from.basis.right, to.basis.right, 1e-6);
  if (angle === null) return null;
  const turn = { angle, cos: Math.cos(angle), sin: Math.sin(angle) };
  const same = (a, b, size) => a.every((x, i) => Math.abs(x - b[i]) <= tolerance * size);
  const pairs = [
    [from.position, to.position, scale],
    [from.basis.forward, to.basis.forward, 1],
    [from.basis.right, to.basis.right, 1],
    [from.basis.up, to.basis.up, 1],
    [from.velocity, to.velocity, 1],
  ];
  return pairs.every(([a, b, size]) => same(turnAbout(a, turn), b, size)) ? turn : null;
}
