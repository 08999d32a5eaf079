// The disk's shift in parts, the new figures' data, and the numbers the
// article quotes, each against an independent closed form.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { B_CRIT, DISK_DEFAULTS } from '../../src/physics/constants.js';
import { beamingContrast, beamingContrastClosedForm, dopplerSwingInclination, ringShift, ringShifts, thinDiskPeakRadius, thinDiskTemperature } from '../../src/physics/diskShift.js';
import { diskRedshift, orbitalSpeed } from '../../src/physics/redshift.js';
import { shadowCurves, coordinateExcess, coordinateExcessPeak } from '../../figures/shadowSizeData.js';
import { rayInPlane } from '../../figures/rayPlaneData.js';
import { shiftCurves } from '../../figures/diskShiftsData.js';
import { NUMBERS } from '../../src/page/numbers.js';
import { deflectionFromInfinity } from '../../src/physics/exact.js';
import { kerrDiskRedshift } from '../../src/physics/kerrMarch.js';
import { zamo } from '../../src/physics/kerr.js';
import { orbitPosition } from '../../src/physics/orbit.js';
import { resolveScene } from '../../src/physics/scene.js';
import { crossingShift, tracePixel } from '../../src/physics/trace.js';
import { fallSpeed, fallingShadowAtHorizon, movingShadowRadius } from '../../src/physics/motion.js';
import { shadowAngularRadius } from '../../src/physics/shadow.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

describe('the disk’s shift in parts', () => {
  it('splits g into a gravitational factor √(1 − 1/r) and a Doppler factor whose product is diskRedshift', () => {
    for (const [r, i, phi] of [[3, 70, 0.3], [6, 30, 2], [11, 89, 4.4]]) {
      const s = ringShift(r, i, phi);
      expect(s.gravitational).toBeCloseTo(Math.sqrt(1 - 1 / r), 15);
      expect(s.gravitational * s.doppler).toBeCloseTo(s.g, 15);
      const c = [0, Math.cos((i * Math.PI) / 180), Math.sin((i * Math.PI) / 180)];
      expect(s.g).toBe(diskRedshift([r * Math.cos(phi), 0, r * Math.sin(phi)], c.map((x) => -x)));
    }
  });

  it('gives the beaming contrast of the closed form ((1 + β sin i)/(1 − β sin i))³: 27 edge-on at the ISCO', () => {
    expect(beamingContrast(3, 90)).toBeCloseTo(27, 12);
    for (const i of [10, 45, 70, 84]) {
      for (const r of [3, 6, 12]) expect(beamingContrast(r, i) / beamingContrastClosedForm(r, i) - 1).toBeLessThan(1e-12);
    }
    expect(beamingContrast(3, 70, 4)).toBeCloseTo(((1 + 0.5 * Math.sin((70 * Math.PI) / 180)) / (1 - 0.5 * Math.sin((70 * Math.PI) / 180))) ** 4, 10);
  });

  it('puts the zero-torque thin disk’s hottest ring at 49/36 of its inner edge (found here by a search)', () => {
    let lo = 3.0001;
    let hi = 30;
    for (let k = 0; k < 200; k++) {
      const a = lo + (hi - lo) / 3;
      const b = hi - (hi - lo) / 3;
      if (thinDiskTemperature(a, 3) < thinDiskTemperature(b, 3)) lo = a;
      else hi = b;
    }
    expect(thinDiskPeakRadius(3)).toBeCloseTo((lo + hi) / 2, 6); // a search on a smooth peak finds it to ~√ε
    expect(thinDiskPeakRadius(3)).toBeCloseTo(4.0833, 4);
  });

  it('the shift figure’s curves: a flat gravitational factor, g least at 0° and greatest at 180°', () => {
    const { points, contrast } = shiftCurves(70);
    expect(new Set(points.map((p) => p.gravitational)).size).toBe(1);
    const gs = points.map((p) => p.g);
    expect(gs.indexOf(Math.min(...gs))).toBe(0);
    expect(points[gs.indexOf(Math.max(...gs))].degrees).toBeCloseTo(180, 9);
    expect(contrast).toBeCloseTo(beamingContrastClosedForm(3, 70), 10);
  });
});

describe('the new figures’ data', () => {
  it('shadow size: the static curve is Synge’s formula; the coordinate camera’s shadow is 2.6% wider at r0 = 20', () => {
    const { static: curve, coordinate } = shadowCurves();
    for (const p of curve.filter((q) => q.r0 >= 1.5)) {
      expect(p.degrees).toBeCloseTo((Math.asin((B_CRIT * Math.sqrt(1 - 1 / p.r0)) / p.r0) * 180) / Math.PI, 10);
    }
    for (const p of curve.filter((q) => q.r0 < 1.5)) expect(p.degrees).toBeGreaterThan(90);
    expect(coordinate.every((p) => Number.isFinite(p.degrees))).toBe(true);
    expect(coordinateExcess(20)).toBeCloseTo(0.0257, 3);
  });

  it('round a spinning hole the gravitational part of g depends on the photon\'s ξ (the dragging), at rest it does not', () => {
    const r = 3;
    const grav = (spin, xi) => kerrDiskRedshift(r, spin, xi, 1, { doppler: false }); // a camera far away: E_cam = 1
    const { omega, alpha } = zamo(r, Math.PI / 2, 0.9);
    for (const xi of [-4, 0, 3]) expect(grav(0.9, xi)).toBeCloseTo(alpha / (1 - omega * xi), 12); // α(1 − ω_cam ξ)/(α_cam(1 − ωξ)), ω_cam = 0, α_cam = 1
    expect(Math.abs(grav(0.9, 3) - grav(0.9, -4))).toBeGreaterThan(0.05);
    expect(grav(0, 3)).toBeCloseTo(grav(0, -4), 14);
    expect(fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8')).toContain('no longer the same all round the ring as in section 6');
  });

  it('Figure 3\'s caption: its ray at b = 3.6 (1.39 bc) turns through 61°, as the exact deflection from infinity says', () => {
    expect(NUMBERS['flat-curved-b']({})).toBe('3.6');
    expect(NUMBERS['flat-curved-b-over-bc']({})).toBe((3.6 / B_CRIT).toFixed(2));
    // The figure's ray starts 60 rs out, so a hair of the bending (4e-3°) is not in it; rounded, the two agree.
    expect(NUMBERS['flat-curved-deflection']({})).toBe(((deflectionFromInfinity(3.6) * 180) / Math.PI).toFixed(0));
    expect(fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8')).toContain('data-number="flat-curved-deflection"');
  });

  it('the Doppler part swings above one only above 15.5° of inclination at the inner edge, below it stays under one all round', () => {
    const edge = dopplerSwingInclination(DISK_DEFAULTS.inner);
    expect(edge).toBeCloseTo((Math.asin((1 - Math.sqrt(0.75)) / 0.5) * 180) / Math.PI, 12); // β = 1/2, 1/γ = √(3/4)
    const highest = (i) => Math.max(...ringShifts(DISK_DEFAULTS.inner, i, 720).map((p) => p.doppler));
    expect(highest(edge + 0.1)).toBeGreaterThan(1);
    expect(highest(edge - 0.1)).toBeLessThan(1);
    expect(highest(5)).toBeLessThan(1); // the slider's lowest inclination
    expect(NUMBERS['doppler-swing-inclination']({})).toBe(edge.toFixed(1));
    expect(fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8')).toContain('data-number="doppler-swing-inclination"');
  });

  it('the coordinate camera\'s excess is not monotonic: widest near 2.9 rs, zero at the photon sphere, negative inside', () => {
    const peak = coordinateExcessPeak();
    // The search's answer is the maximum over a fine grid of the same range.
    let grid = 0;
    for (let r0 = 1.5; r0 < 20; r0 += 1e-3) grid = Math.max(grid, coordinateExcess(r0));
    expect(peak.excess).toBeGreaterThanOrEqual(grid - 1e-9);
    expect(peak.r0).toBeGreaterThan(2.8);
    expect(peak.r0).toBeLessThan(3);
    expect(coordinateExcess(1.5)).toBeCloseTo(0, 12);
    for (const r0 of [1.4, 1.2, 1.05]) expect(coordinateExcess(r0)).toBeLessThan(0);
    expect(NUMBERS['seed-shadow-excess-peak']({})).toBe((100 * peak.excess).toFixed(1));
    expect(NUMBERS['seed-shadow-excess-peak-r']({})).toBe(peak.r0.toFixed(1));
    expect(NUMBERS['seed-shadow-deficit-12']({})).toBe((-100 * coordinateExcess(1.2)).toFixed(0));
  });

  it('ray plane: the ray meets the disk plane only at φ0 + kπ, on the line where the planes cut', () => {
    const data = rayInPlane();
    expect(data.fate).toBe('escaped');
    expect(data.crossings.length).toBe(3);
    for (const c of data.crossings) {
      const angle = Math.atan2(c.y, c.x) - c.phi;
      expect(Math.abs(Math.atan2(Math.sin(angle), Math.cos(angle)))).toBeLessThan(1e-9);
      expect(Math.hypot(c.x, c.y)).toBeCloseTo(c.r, 9);
    }
    expect(data.crossings.map((c) => c.k)).toEqual([0, 1, 2]);
  });
});

describe('the numbers the article quotes', () => {
  const html = fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8');
  const state = { inclination: 70 };

  it('are all computed, and all used', () => {
    const used = new Set([...html.matchAll(/data-number="([^"]+)"/g)].map((m) => m[1]));
    expect([...used].sort()).toEqual(Object.keys(NUMBERS).sort());
  });

  it('agree with closed forms computed here', () => {
    const deg = Math.PI / 180;
    const synge = (r0) => Math.asin((B_CRIT * Math.sqrt(1 - 1 / r0)) / r0);
    const flat = (r0) => Math.asin(1 / (r0 * Math.sqrt(1 / B_CRIT ** 2 + 1 / r0 ** 3)));
    expect(NUMBERS['seed-shadow-excess'](state)).toBe((100 * (flat(20) / synge(20) - 1)).toFixed(1));
    expect(NUMBERS['seed-shadow-excess'](state)).toBe('2.6');
    expect(NUMBERS['shadow-20-degrees'](state)).toBe((synge(20) / deg).toFixed(2));
    expect(NUMBERS['contrast-edge-on'](state)).toBe('27');
    const b = 0.5 * Math.sin(70 * deg);
    // Along straight paths, the closed form; along the renderer's bent rays (bent-shift.test.js) less.
    expect(NUMBERS['contrast-map-straight'](state)).toBe((((1 + b) / (1 - b)) ** 3).toFixed(1));
    expect(NUMBERS['contrast-map-straight'](state)).toBe('21.3');
    expect(NUMBERS['contrast-map-bolometric-straight'](state)).toBe((((1 + b) / (1 - b)) ** 4).toFixed(0));
    expect(NUMBERS['contrast-map'](state)).toBe('20.3');
    expect(NUMBERS['contrast-map-bolometric'](state)).toBe('55');
    expect(NUMBERS['contrast-edge-on-bent-offset'](state)).toBe('29');
    // A drop from rest at 20 passes the ISCO at √((1/3 − 1/20)/(1 − 1/20)).
    expect(NUMBERS['drop-speed-3'](state)).toBe(Math.sqrt((1 / 3 - 1 / 20) / (1 - 1 / 20)).toFixed(2));
    expect(NUMBERS['peak-radius'](state)).toBe(((49 / 36) * DISK_DEFAULTS.inner).toFixed(1));
    expect(NUMBERS['map-inclination']({ inclination: 45 })).toBe('45');
    expect(NUMBERS['bc-over-horizon'](state)).toBe(((3 * Math.sqrt(3)) / 2).toFixed(1));
    expect(NUMBERS['escape-radius'](state)).toBe('40'); // the seed's escape radius, in its own words
  });

  it('the moving camera’s numbers: the ISCO orbit at c/2, the fall at √(1/3) c there, the shadows by aberration', () => {
    const deg = 180 / Math.PI;
    const moving = (r0) => {
      const psi = Math.asin((B_CRIT * Math.sqrt(1 - 1 / r0)) / r0);
      const rest = r0 >= 1.5 ? psi : Math.PI - psi;
      const beta = Math.sqrt(1 / r0);
      return [rest * deg, Math.acos((Math.cos(rest) + beta) / (1 + beta * Math.cos(rest))) * deg];
    };
    expect(NUMBERS['orbit-speed-isco'](state)).toBe('0.50');
    expect(NUMBERS['fall-speed-3'](state)).toBe(Math.sqrt(1 / 3).toFixed(2));
    expect(NUMBERS['fall-speed-20'](state)).toBe('0.22'); // √(1/20): Figure 18's fall, from rest at infinity, passing 20 rs
    expect(NUMBERS['fall-shadow-3-rest'](state)).toBe(moving(3)[0].toFixed(0));
    expect(NUMBERS['fall-shadow-3'](state)).toBe(moving(3)[1].toFixed(0));
    expect(NUMBERS['fall-shadow-12-rest'](state)).toBe(moving(1.2)[0].toFixed(0));
    expect(NUMBERS['fall-shadow-12'](state)).toBe(moving(1.2)[1].toFixed(0));
    expect(Number(NUMBERS['fall-shadow-12-rest'](state))).toBeGreaterThan(90); // more than half the sky, as the text says
    expect(NUMBERS['fall-shadow-20'](state)).toBe(moving(20)[1].toFixed(1));
    expect(NUMBERS['fall-shadow-20-rest'](state)).toBe(moving(20)[0].toFixed(1));
  });

  it('the falling camera\'s shadow: smaller than the hovering one\'s at every radius, growing all the way in, to 2 arctan(rs/bc) at the horizon', () => {
    const deg = 180 / Math.PI;
    const falling = (r0) => movingShadowRadius(shadowAngularRadius(r0), fallSpeed(r0));
    const radii = [40, 20, 10, 6, 3, 2, 1.5, 1.2, 1.05, 1.01, 1.001, 1 + 1e-6];
    for (let i = 1; i < radii.length; i++) expect(falling(radii[i])).toBeGreaterThan(falling(radii[i - 1]));
    for (const r0 of radii) expect(falling(r0)).toBeLessThan(shadowAngularRadius(r0));
    // The limit in closed form: cos ψ = (bc² − 1)/(bc² + 1) = 23/31 at rs = 1.
    expect(fallingShadowAtHorizon()).toBeCloseTo(Math.acos(23 / 31), 14);
    expect(Math.abs(falling(1 + 1e-10) - fallingShadowAtHorizon())).toBeLessThan(1e-6);
    expect(NUMBERS['fall-shadow-horizon'](state)).toBe((Math.acos(23 / 31) * deg).toFixed(1));
    expect(html).toContain('data-number="fall-shadow-horizon"');
  });

  it('and the formulas’ numbers match the physics core', () => {
    // b_c ≈ 2.598 r_s, v(ISCO) = c/2 and (1 + β)/(1 − β) = 3 at the ISCO, as typeset in the article.
    expect(html).toContain(`b_c = \\frac{3\\sqrt3}{2}\\,r_s \\approx ${B_CRIT.toFixed(3)}\\,r_s`);
    expect(orbitalSpeed(DISK_DEFAULTS.inner)).toBeCloseTo(0.5, 15);
    expect(html).toContain('v(3\\,r_s) = \\tfrac12\\,c');
    const beta = orbitalSpeed(DISK_DEFAULTS.inner);
    expect((1 + beta) / (1 - beta)).toBeCloseTo(3, 14);
    expect(html).toContain('(1+\\beta)/(1-\\beta) = 3');
  });
});

describe('a camera riding a circular orbit in the disk\'s plane', () => {
  // The camera's 4-velocity and the gas's on its own orbit are both ∝ ∂t + Ω∂φ (the same Ω,
  // the same u^t), so k·u is the same for both and light from any gas on that orbit, near side,
  // far side or a lensed image, arrives with g = 1; only gas at other radii is shifted. It holds
  // for that orbit only (a camera on any other path sees its own radius shifted). The
  // prograde orbit at r0 = 6, in the plane (inclination 90°), the camera's own place excluded.
  const r0 = 6;
  const W = 64;
  const H = 64;
  const scene = resolveScene({ camera: { position: orbitPosition(r0, 90), motion: 'orbit', fov: 90 }, effects: { diskVolume: false } });
  const camera = scene.camera.position;
  const elsewhere = (c) => Math.hypot(c.point[0] - camera[0], c.point[1] - camera[1], c.point[2] - camera[2]) > 1e-3;
  const crossingsAt = (px, py) => {
    const t = tracePixel(scene, W, H, px, py);
    return { t, crossings: t.crossings.filter(elsewhere) };
  };

  it('receives the light of gas on its own orbit at g = 1, on the near side and the far, and of gas elsewhere shifted', () => {
    const onOrbit = [];
    const others = [];
    for (let px = 1.5; px < W; px += 4) {
      for (const k of [0, 1]) {
        // Down each column, where the k-th crossing's radius passes r0, bisected on the pixel's height.
        const radius = (py) => crossingsAt(px, py).crossings[k]?.r;
        let prev = null;
        for (let py = 0.5; py < H; py += 0.5) {
          const { t, crossings } = crossingsAt(px, py);
          for (const c of crossings) if (c.r >= scene.disk.inner && c.r <= scene.disk.outer && Math.abs(c.r - r0) > 0.5) others.push(crossingShift(scene, c, t.shift, null));
          const r = radius(py);
          if (prev !== null && r !== undefined && Math.sign(prev.r - r0) !== Math.sign(r - r0)) {
            let [lo, hi] = [prev.py, py];
            for (let i = 0; i < 60; i++) {
              const mid = (lo + hi) / 2;
              const rm = radius(mid);
              if (rm === undefined) break;
              if (Math.sign(rm - r0) === Math.sign(prev.r - r0)) lo = mid;
              else hi = mid;
            }
            const at = crossingsAt(px, (lo + hi) / 2);
            const c = at.crossings[k];
            if (c && Math.abs(c.r - r0) < 1e-9) onOrbit.push(crossingShift(scene, c, at.t.shift, null));
          }
          prev = r === undefined ? null : { r, py };
        }
      }
    }
    // Measured: 20 crossings at r0 (first crossings, above and below the plane; no second crossing of these columns passes r0).
    expect(onOrbit.length).toBeGreaterThanOrEqual(16);
    for (const g of onOrbit) expect(Math.abs(g - 1)).toBeLessThan(1e-6); // measured ≤ 1.5e-8
    expect(Math.min(...others)).toBeLessThan(0.8); // and gas at other radii is shifted both ways
    expect(Math.max(...others)).toBeGreaterThan(1.1);
  });
});
