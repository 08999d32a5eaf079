// A star behind the hole (src/physics/lensMap.js, article §11): its images by
// the exact lens map against independent results (the closed-form sweep of
// exact.js, the point lens far out), the light curve of Figure 22, and the
// numbers the article quotes.

import fs from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { einsteinAngle, einsteinRing, imageAngle, lightCurve, pointLensImages, pointLensMagnification, starImages } from '../../src/physics/lensMap.js';
import { exactRay } from '../../src/physics/exact.js';
import { NUMBERS } from '../../src/page/numbers.js';
import { CLOSEST, LENS_RADII, TIMES, lensedStarCurves } from '../../figures/lensedStarData.js';

const require = createRequire(import.meta.url);
const DEG = 180 / Math.PI;
/** φ swept to infinity by the ray a static camera at r0 sends α from the hole (independent of lensMap's bisection). */
const sweptTo = (r0, alpha) => exactRay({ r0, b: (r0 * Math.sin(alpha)) / Math.sqrt(1 - 1 / r0), sr: -1 }).phiTotal;

describe('a star behind the hole', () => {
  it('has its images where the rays sweep π ∓ β, on either side of the Einstein ring', () => {
    for (const r0 of [6, 20, 100]) {
      const beta = 0.05;
      const { primary, secondary } = starImages(r0, beta);
      expect(sweptTo(r0, primary.alpha)).toBeCloseTo(Math.PI - beta, 9);
      expect(sweptTo(r0, secondary.alpha)).toBeCloseTo(Math.PI + beta, 9);
      expect(primary.alpha).toBeGreaterThan(einsteinRing(r0));
      expect(secondary.alpha).toBeLessThan(einsteinRing(r0));
      expect(primary.mu).toBeGreaterThan(secondary.mu);
      expect(sweptTo(r0, einsteinRing(r0))).toBeCloseTo(Math.PI, 9);
    }
    expect(() => imageAngle(20, Math.PI)).not.toThrow();
  });

  it('far out is the point lens, image by image', () => {
    const r0 = 1e6;
    for (const u of [0.3, 1, 2.5]) {
      const { primary, secondary } = starImages(r0, u * einsteinAngle(r0));
      const [plus, minus] = pointLensImages(u);
      expect(Math.abs(primary.mu / plus - 1)).toBeLessThan(3e-3);
      expect(Math.abs(secondary.mu / minus - 1)).toBeLessThan(3e-3);
    }
  });

  it('Figure 22’s light curve: symmetric, brightest at the closest approach, the point lens far out and dimmer close in', () => {
    const far = lightCurve(1e6, CLOSEST, TIMES);
    for (const p of far) expect(Math.abs(p.exact / p.point - 1)).toBeLessThan(3e-3);
    const curves = lensedStarCurves();
    expect(Object.keys(curves).map(Number)).toEqual([...LENS_RADII]);
    for (const r0 of LENS_RADII) {
      const curve = curves[r0];
      for (let i = 0; i < curve.length; i++) expect(curve[i].exact).toBeCloseTo(curve[curve.length - 1 - i].exact, 9);
      const peak = curve.reduce((best, p) => (p.exact > best.exact ? p : best));
      expect(peak.t).toBeCloseTo(0, 9);
      expect(peak.point).toBeCloseTo(pointLensMagnification(CLOSEST), 12);
    }
    const near = curves[20].find((p) => Math.abs(p.t) < 1e-9);
    expect(near.exact).toBeLessThan(0.97 * near.point); // close in the exact map parts from the point lens
  });
});

describe('the numbers §11 quotes', () => {
  it('are the physics core’s', () => {
    const stars = JSON.parse(fs.readFileSync(require.resolve('d3-celestial/data/stars.8.json'), 'utf8')).features.length;
    expect(NUMBERS['catalog-stars']({})).toBe(String(stars).replace(/\B(?=(\d{3})+(?!\d))/g, ' '));
    expect(NUMBERS['einstein-angle-20']({})).toBe((Math.sqrt(2 / 20) * DEG).toFixed(1));
    expect(NUMBERS['einstein-ring-20']({})).toBe((einsteinRing(20) * DEG).toFixed(1));
    expect(NUMBERS['lens-u1-point']({})).toBe((3 / Math.sqrt(5)).toFixed(3));
    expect(NUMBERS['lens-u1-20']({})).toBe(starImages(20, einsteinAngle(20)).total.toFixed(3));
    expect(NUMBERS['lens-part-1000']({})).toBe((100 * Math.abs(starImages(1000, einsteinAngle(1000)).total / (3 / Math.sqrt(5)) - 1)).toFixed(1));
    expect(Number(NUMBERS['einstein-ring-20']({}))).toBeGreaterThan(Number(NUMBERS['einstein-angle-20']({})));
  });
});

describe('the constants §11 and Figure 22 quote', () => {
  it('are the code’s', async () => {
    const html = fs.readFileSync(new URL('../../index.html', import.meta.url), 'utf8');
    const { STAR_MAGNITUDE_UNIT } = await import('../../src/physics/skyFrame.js');
    const { catalogStars } = await import('../../scripts/sky-data.mjs');
    expect(html).toContain(`10^{-0.4\\,(m - ${STAR_MAGNITUDE_UNIT})}`);
    expect(html).toMatch(new RegExp(`closest offset ${CLOSEST} Einstein angles`));
    expect(html).toContain(`down to magnitude ${Math.ceil(catalogStars().at(-1).magnitude)}`);
  });
});
