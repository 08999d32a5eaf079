// The exact reference tables (see tests/fixtures/README.md).
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';

export const oracle = JSON.parse(fs.readFileSync(fileURLToPath(new URL('../fixtures/oracle-reference.json', import.meta.url)), 'utf8'));
export const num = (s) => (typeof s === 'number' ? s : parseFloat(s));

/** Camera position and coordinate direction for a deflection_finite-style row: the ray in the x–z plane. */
export function planarRay(r0, thetaCoord) {
  // Outward radial along +x; the ray turns towards +z.
  return { origin: [r0, 0, 0], direction: [Math.cos(thetaCoord), 0, Math.sin(thetaCoord)] };
}
