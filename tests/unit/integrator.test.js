// The ray march (src/physics/integrator.js and plane.js, twins of
// shaders/verlet.glsl and plane.glsl) at every quality preset against the
// exact reference. The bounds are the errors measured for each preset (worst
// case over the oracle's rows, with headroom of about 1.5–3×): honest numbers,
// not targets. The Verlet march stops at r = 40 and is compared with the exact
// direction there; the plane march runs out to infinity and is compared there.
import { describe, expect, it } from 'vitest';
import {
  B_CRIT, PRESET_NAMES, QUALITY_PRESETS, cross, diskRedshift, exactFate, exactRay, localToCoordinate, traceRay,
} from './physics.js';
import { num, oracle, planarRay } from './oracle.js';

/** Escape-direction error (rad) at the escape radius, rays with b ≥ 1.5 bc. */
const DIRECTION_ERROR = { seed: 3e-3, draft: 1.5e-4, default: 1e-5, high: 1e-6, reference: 3e-10 };
/** Relative error of the first (direct-image) disk-crossing radius. */
const CROSSING_ERROR = { seed: 8e-3, draft: 5e-5, default: 4e-6, high: 4e-7, reference: 1e-10 };
/** Error of g = ν_obs/ν_emit at that crossing, with the march's direction there (static camera). */
const CROSSING_G_ERROR = { seed: 4e-2, draft: 4e-4, default: 3e-5, high: 3e-6, reference: 1e-9 };
/**
 * Relative drift of the first integral over a ray at 1.5 bc: (|v|² − h²/r³)/h²
 * = 1/b² for Verlet, (du/dφ)² + u² − u³ = 1/b² for the plane march.
 */
const FIRST_INTEGRAL_DRIFT = { seed: 2e-4, draft: 8e-6, default: 3e-7, high: 2e-8, reference: 1e-12 };
/**
 * Rays 1e-3 rad from the critical cone's edge: decided right by every plane
 * preset; the seed's Verlet steps act as if bc were about 0.6% smaller.
 */
const RESOLVES_CONE_EDGE = { seed: false, draft: true, default: true, high: true, reference: true };
/** Velocity Verlet conserves x × v exactly for a central force: only round-off remains. */
const ANGULAR_MOMENTUM_DRIFT = 1e-13;

const polar = (d) => Math.atan2(d[2], d[0]);
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const norm = (a) => Math.hypot(...a);
const fateOf = (t) => ({ escaped: 'escape', horizon: 'capture' })[t.fate] ?? t.fate;

describe.each(PRESET_NAMES)("preset '%s'", (quality) => {
  const trace = (origin, direction) => traceRay(origin, direction, { quality, disk: null, maxSteps: 100000 });

  it('decides the fate of every oracle ray at least 1% from bc', () => {
    for (const row of oracle.deflection_finite.filter((r) => Math.abs(num(r.b_over_bc) - 1) >= 0.01)) {
      const { origin, direction } = planarRay(row.r0, num(row.theta_coord));
      expect(fateOf(trace(origin, direction)), `r0=${row.r0} b/bc=${row.b_over_bc}`).toBe(row.fate);
    }
  });

  it('decides capture or escape on both sides of the critical cone', () => {
    const decidable = (x) => !x.offset_from_cone_edge || (RESOLVES_CONE_EDGE[quality] && Math.abs(num(x.offset_from_cone_edge)) >= 1e-3);
    for (const c of oracle.capture_escape.cases.filter(decidable)) {
      const theta = num(c.theta);
      const origin = [c.r0, 0, 0];
      const d = [Math.cos(theta), 0, Math.sin(theta)];
      const direction = c.convention === 'local' ? localToCoordinate(origin, d) : d;
      expect(fateOf(trace(origin, direction)), `r0=${c.r0} θ=${c.theta_deg}° ${c.convention}`).toBe(c.fate);
    }
  });

  it('never gets a ray near the cone’s edge wrong when its fate guard is on: right or undecided', () => {
    if (!QUALITY_PRESETS[quality].fateGuard) return;
    for (const c of oracle.capture_escape.cases) {
      const theta = num(c.theta);
      const origin = [c.r0, 0, 0];
      const d = [Math.cos(theta), 0, Math.sin(theta)];
      const direction = c.convention === 'local' ? localToCoordinate(origin, d) : d;
      expect([c.fate, 'undecided'], `r0=${c.r0} θ=${c.theta_deg}°`).toContain(fateOf(trace(origin, direction)));
    }
  });

  it(`bends escaping rays (b ≥ 1.5 bc) to within ${DIRECTION_ERROR[quality]} rad of the exact direction`, () => {
    for (const row of oracle.deflection_finite.filter((r) => r.fate === 'escape' && num(r.b_over_bc) >= 1.5)) {
      const { origin, direction } = planarRay(row.r0, num(row.theta_coord));
      const t = trace(origin, direction);
      const exact = exactRay({ r0: row.r0, eps: num(row.b_over_bc) - 1, sr: row.sr });
      const reference = t.orbit ? exact.phiTotal : exact.velocityDirectionAt(norm(t.position));
      const error = Math.abs(wrap(polar(t.direction) - reference));
      expect(error, `r0=${row.r0} b/bc=${row.b_over_bc}`).toBeLessThan(DIRECTION_ERROR[quality]);
    }
  });

  it('finds the direct image of the disk at the exact radius, with the exact redshift', () => {
    for (const row of oracle.disk_crossings) {
      const direction = row.convention === 'local' ? localToCoordinate(row.camera_pos, row.direction) : row.direction;
      const t = trace(row.camera_pos, direction);
      const first = row.crossings[0];
      const found = t.diskCrossings[0];
      expect(Math.abs(found.r - num(first.r)) / num(first.r), row.label).toBeLessThan(CROSSING_ERROR[quality]);
      const g = diskRedshift(found.point, found.direction, num(row.r0));
      expect(Math.abs(g - num(first.g_static_camera)), row.label).toBeLessThan(CROSSING_G_ERROR[quality]);
    }
  });

  it('conserves what it must and tracks the first integral', () => {
    const b = 1.5 * B_CRIT;
    const t = traceRay([0, 0, 30], [b / 30, 0, -Math.sqrt(1 - (b / 30) ** 2)], { quality, disk: null, record: true });
    expect(t.fate).toBe('escaped');
    if (t.orbit) {
      // The plane march keeps h exactly (the plane is fixed); its (u, du/dφ) carry the first integral.
      const { u, w } = t.orbit;
      expect(Math.abs((w * w + u * u - u ** 3) * t.b * t.b - 1)).toBeLessThan(FIRST_INTEGRAL_DRIFT[quality]);
      return;
    }
    // The path records positions only; the final state carries the velocity.
    const hEnd = norm(cross(t.position, t.velocity));
    expect(Math.abs(hEnd - t.h) / t.h).toBeLessThan(ANGULAR_MOMENTUM_DRIFT);
    const r = norm(t.position);
    const v2 = t.velocity.reduce((acc, x) => acc + x * x, 0);
    const invB2 = (v2 - (t.h * t.h) / r ** 3) / (t.h * t.h);
    expect(Math.abs(invB2 * t.b * t.b - 1)).toBeLessThan(FIRST_INTEGRAL_DRIFT[quality]);
  });
});

describe('the exact capture criterion', () => {
  it('gives the oracle’s fate for every finite ray and every cone case', () => {
    for (const row of oracle.deflection_finite) {
      const fate = exactFate(row.r0, row.sr < 0, num(row.b));
      expect(fateOf({ fate }), `r0=${row.r0} b/bc=${row.b_over_bc}`).toBe(row.fate);
    }
    for (const c of oracle.capture_escape.cases) {
      expect(fateOf({ fate: exactFate(c.r0, num(c.theta) > Math.PI / 2, num(c.b)) }), `r0=${c.r0} θ=${c.theta_deg}`).toBe(c.fate);
    }
  });
});

describe('the march, across presets and special rays', () => {
  it('is more accurate at finer presets (r0 = 30, b = 3 bc), the seed last', () => {
    const row = oracle.deflection_finite.find((r) => r.r0 === 30 && r.b_over_bc === '3');
    const exact = exactRay({ r0: 30, eps: 2, sr: -1 });
    const error = (quality) => {
      const { origin, direction } = planarRay(30, num(row.theta_coord));
      const t = traceRay(origin, direction, { quality, disk: null });
      const reference = t.orbit ? exact.phiTotal : exact.velocityDirectionAt(norm(t.position));
      return Math.abs(wrap(polar(t.direction) - reference));
    };
    const order = ['reference', 'high', 'default', 'draft', 'seed'].map(error);
    for (let i = 1; i < order.length; i++) expect(order[i - 1]).toBeLessThan(order[i]);
  });

  it('marches a ray aimed straight at the hole (h = 0) into the horizon without NaN', () => {
    const t = traceRay([0, 0, 20], [0, 0, -1], { quality: 'seed' });
    expect(t.fate).toBe('horizon');
    expect(t.position.every(Number.isFinite)).toBe(true);
  });

  it('lets a ray straight away from the hole escape unbent', () => {
    const t = traceRay([0, 0, 20], [0, 0, 1], { quality: 'seed' });
    expect(t.fate).toBe('escaped');
    expect(t.skyDirection).toEqual([0, 0, 1]);
  });

  it('takes a far camera straight to the escape sphere and still bends its rays right', () => {
    // b ≈ 3 bc from r0 = 1e4: the march starts at r = 40 on the asymptote, and the
    // escape direction must match the exact orbit from r0 as well as a near start does.
    const r0 = 1e4;
    const theta = Math.PI - Math.asin((3 * B_CRIT) / r0);
    const { origin, direction } = planarRay(r0, theta);
    const far = traceRay(origin, direction, { quality: 'seed', disk: null });
    expect(far.fate).toBe('escaped');
    expect(far.steps).toBeLessThan(200);
    const exact = exactRay({ r0, b: far.b, sr: -1 });
    const error = Math.abs(wrap(polar(far.direction) - exact.velocityDirectionAt(norm(far.position))));
    expect(error).toBeLessThan(3e-4); // the seed's error at 3 bc from r0 = 30 is 1.9e-4
    // Without the radial speed-up on entering the sphere the first integral would be off by h²/40³.
    const v2 = far.velocity.reduce((acc, x) => acc + x * x, 0);
    const r = norm(far.position);
    expect(Math.abs(((v2 - (far.h * far.h) / r ** 3) / (far.h * far.h)) * far.b * far.b - 1)).toBeLessThan(1e-6);
  });

  it('reports a ray that runs out of steps as undecided, never as escaped', () => {
    const t = traceRay([0, 0, 20], [0.05, 0, -1], { quality: 'seed', maxSteps: 10 });
    expect(t.fate).toBe('undecided');
    expect(t.skyDirection).toBeNull();
  });

  it('records the path for the figures when asked', () => {
    const t = traceRay([0, 0, 20], [0.2, 0, -1], { quality: 'seed', record: true });
    expect(t.path.length).toBe(t.steps + 1);
    expect(t.path[0]).toEqual([0, 0, 20]);
    expect(t.path.at(-1)).toEqual(t.position);
  });

  it('rejects bad input with errors that name it', () => {
    expect(() => traceRay([0, 0, NaN], [0, 0, -1])).toThrow(/origin must be three finite numbers/);
    expect(() => traceRay([0, 0, 20], [0, 0, 0])).toThrow(/zero vector/);
    expect(() => traceRay([0, 0, 20], [0, 0, -1], { quality: 'fast' })).toThrow(/unknown preset "fast"/);
    expect(() => traceRay([0, 0, 20], [0, 0, -1], { quality: { stepFactor: -1 } })).toThrow(/quality.stepFactor/);
  });
});
