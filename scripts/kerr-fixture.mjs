// Writes tests/fixtures/kerr-oracle.json: what the Kerr tests need of the
// exact Kerr reference (../shared/oracle/kerr/kerr-reference.json, 40-digit
// values along two independent routes): per spin the horizons, ISCOs and
// photon orbits (with their 25-digit strings), and every fourth point of the
// critical curve at each inclination, and the rays from ZAMO cameras (their
// constants, fate, direction at infinity and disk-plane crossings).
// Usage: node scripts/kerr-fixture.mjs [path to kerr-reference.json]

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const source = process.argv[2] ?? path.join(ROOT, '../shared/oracle/kerr/kerr-reference.json');
const oracle = JSON.parse(fs.readFileSync(source, 'utf8'));
const every = (list, n) => list.filter((_, i) => i % n === 0);
const spins = oracle.spins.map((s) => ({
  a_star: s.a_star,
  r_plus: s.r_plus,
  r_minus: s.r_minus,
  r_isco_pro: s.r_isco_pro,
  r_isco_retro: s.r_isco_retro,
  r_photon_pro: s.r_photon_pro,
  r_photon_retro: s.r_photon_retro,
  strings: s.strings,
  critical_curves: s.critical_curves.map((c) => ({
    theta_o_deg: c.theta_o_deg,
    r_p_range: c.r_p_range,
    points: c.alpha_beta.length,
    stride: 4,
    alpha_beta: every(c.alpha_beta, 4),
    r_p: every(c.r_p, 4),
    xi_eta: every(c.xi_eta, 4),
  })),
  rays: s.rays.map((r) => ({
    id: r.id,
    kind: r.kind,
    r0: r.camera.r0,
    theta0: r.camera.theta0,
    n_zamo: r.n_zamo,
    delta_rad: r.delta_rad ?? null,
    xi: r.xi,
    eta: r.eta,
    E_cam: r.E_cam,
    fate: r.fate,
    theta_inf: r.theta_inf,
    phi_inf: r.phi_inf,
    crossings: r.crossings.map((c) => ({ r: c.r, g: c.g })),
  })),
}));
const out = { source: 'shared/oracle/kerr/kerr-reference.json (see its README for the conventions)', units: oracle.meta.units, spins };
fs.writeFileSync(path.join(ROOT, 'tests/fixtures/kerr-oracle.json'), `${JSON.stringify(out)}\n`);
console.log(`${spins.length} spins, ${spins[0].critical_curves.length} inclinations each`);
