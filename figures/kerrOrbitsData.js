// The numbers behind the orbits-against-spin figure (src/physics/kerr.js):
// over spins from −0.999 to 0.999 (negative: the hole turns against the
// disk), the outer horizon, the circular photon orbit and the innermost stable
// orbit of gas moving with the disk (along +y), and those of the other sense.

import { kerrDiskIsco, kerrHorizons, kerrIscoRadii, kerrPhotonOrbitRadii } from '../src/physics/kerr.js';

const LIMIT = 0.999;
const SAMPLES = 121;

/** The radii at one spin: { horizon, photonWith, photonAgainst, iscoWith, iscoAgainst } (with or against the disk's gas). */
export function orbitRadii(spin) {
  const photon = kerrPhotonOrbitRadii(spin);
  const isco = kerrIscoRadii(spin);
  const withDisk = spin >= 0;
  return {
    horizon: kerrHorizons(spin).outer,
    photonWith: withDisk ? photon.prograde : photon.retrograde,
    photonAgainst: withDisk ? photon.retrograde : photon.prograde,
    iscoWith: kerrDiskIsco(spin),
    iscoAgainst: withDisk ? isco.retrograde : isco.prograde,
  };
}

/** Each radius as a curve over spin: { key: [[spin, r], …] }. */
export function orbitCurves() {
  const spins = Array.from({ length: SAMPLES }, (_, i) => -LIMIT + (2 * LIMIT * i) / (SAMPLES - 1));
  const rows = spins.map((s) => [s, orbitRadii(s)]);
  return Object.fromEntries(Object.keys(rows[0][1]).map((key) => [key, rows.map(([s, r]) => [s, r[key]])]));
}
