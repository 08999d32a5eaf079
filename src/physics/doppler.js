// Special-relativistic kinematics for the article's §6 figures: the
// wavefronts of a moving source and the aberration of its light.
// Speeds in units of c; the source moves along +x.

/**
 * Circles a source moving at speed v has emitted once every `period`, seen
 * at time 0: the k-th was sent at t = −k·period from x = v·t and has grown to
 * radius c·k·period since (k = 1 … count). Returns [{ cx, cy, r, t }].
 */
export function wavefronts(v, count, period = 1) {
  if (!(v >= 0 && v < 1)) throw new RangeError(`wavefronts: v must lie in [0, 1), got ${v}`);
  return Array.from({ length: count }, (_, i) => {
    const t = -(i + 1) * period;
    return { cx: v * t, cy: 0, r: -t, t };
  });
}

/**
 * Relativistic aberration: a ray at angle θ' from the direction of motion in
 * the source's frame leaves at θ in ours, cos θ = (cos θ' + β)/(1 + β cos θ'),
 * boosted by the Doppler factor δ = γ(1 + β cos θ') = 1/[γ(1 − β cos θ)].
 */
export function aberrate(thetaSource, beta) {
  if (!(beta >= 0 && beta < 1)) throw new RangeError(`aberrate: β must lie in [0, 1), got ${beta}`);
  const c = Math.cos(thetaSource);
  const gamma = 1 / Math.sqrt(1 - beta * beta);
  const cosTheta = (c + beta) / (1 + beta * c);
  // The sign of sin θ is that of sin θ'; acos loses it.
  const theta = Math.sign(Math.sin(thetaSource) || 1) * Math.acos(Math.min(1, Math.max(-1, cosTheta)));
  return { theta, doppler: gamma * (1 + beta * c) };
}
