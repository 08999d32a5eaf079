// The numbers behind figure 1 (article §2): one ray with the same "straight
// ahead" start, without the hole (a line) and with it (traced by the physics
// core), plus a grid drawn pulled towards the mass, which is a sketch only.

import { traceRay } from '../src/physics/integrator.js';

export const IMPACT = 3.6;
const START = 60;

/** { straight: [[x, y], [x, y]], curved: [[x, y], …], deflection } for the ray of impact parameter IMPACT. */
export function flatAndCurved() {
  const trace = traceRay([-START, 0, IMPACT], [1, 0, 0], { quality: 'reference', disk: null, record: true });
  const curved = trace.path.map(([x, , z]) => [x, z]);
  if (trace.fate === 'escaped') curved.push([curved.at(-1)[0] + 40 * trace.skyDirection[0], curved.at(-1)[1] + 40 * trace.skyDirection[2]]);
  return {
    straight: [[-START, IMPACT], [START, IMPACT]],
    curved,
    deflection: Math.atan2(-trace.skyDirection[2], trace.skyDirection[0]),
  };
}

/** The sketched grid: lines of constant x and y, each point pulled towards the centre by a smooth dimple. */
export function warpedGrid(extent = 8, lines = 17, samples = 80) {
  const pull = ([x, y]) => {
    const r = Math.hypot(x, y);
    const s = 1 - 1.6 / (r * r + 2.2);
    return [x * s, y * s];
  };
  const grid = [];
  for (let i = 0; i < lines; i++) {
    const c = -extent + (2 * extent * i) / (lines - 1);
    const along = Array.from({ length: samples }, (_, k) => -extent + (2 * extent * k) / (samples - 1));
    grid.push(along.map((t) => pull([t, c])), along.map((t) => pull([c, t])));
  }
  return grid;
}
