// The disk's g seen from far away with the light's path bent (src/physics/bentShift.js),
// against the renderer's own march: the photon sent from the ring point along the direction
// directImage finds reaches the camera's direction at infinity, and the renderer's own
// formula (diskRedshift) at that point and direction gives the same g.
import { describe, expect, it } from 'vitest';
import { bentBeamingContrast, bentRingShift, directImage } from '../../src/physics/bentShift.js';
import { localToCoordinate } from '../../src/physics/camera.js';
import { DISK_DEFAULTS } from '../../src/physics/constants.js';
import { beamingContrast, beamingContrastClosedForm, towardsCamera } from '../../src/physics/diskShift.js';
import { traceRay } from '../../src/physics/integrator.js';
import { diskRedshift } from '../../src/physics/redshift.js';
import { angleBetween, scale } from '../../src/physics/vec3.js';

const ISCO = DISK_DEFAULTS.inner;

describe('the ring seen with its light bent', () => {
  it.each([90, 70, 30])('at inclination %i°, each azimuth\'s photon reaches the camera, with the renderer\'s g', (inclination) => {
    const toCamera = towardsCamera(inclination);
    for (let k = 0; k < 24; k++) {
      const phi = (2 * Math.PI * (k + 0.25)) / 24;
      const point = [ISCO * Math.cos(phi), 0, ISCO * Math.sin(phi)];
      const { n } = directImage(point, toCamera);
      const marched = traceRay(point, localToCoordinate(point, n), { quality: 'reference', disk: null });
      expect(marched.fate).toBe('escaped');
      expect(angleBetween(marched.skyDirection, toCamera), `φ = ${phi}`).toBeLessThan(1e-6);
      const g = diskRedshift(point, localToCoordinate(point, scale(n, -1)));
      expect(bentRingShift(ISCO, inclination, phi).g).toBeCloseTo(g, 12);
    }
  });

  it('puts the extremes round the far side and changes the contrast the article quotes (§6)', () => {
    // Edge on, the bent photon can still leave along the gas's velocity: the contrast stays
    // ((1 + β)/(1 − β))³ = 27, but at 29° round the far side of the ring, not at its two ends.
    const edgeOn = bentBeamingContrast(ISCO, 90);
    expect(edgeOn.contrast).toBeCloseTo(beamingContrastClosedForm(ISCO, 90), 6);
    // (φ from the receding end towards the camera's side: 180°–360° is the far side.)
    expect(edgeOn.max.phi - 180).toBeCloseTo(29.07, 1);
    expect(360 - edgeOn.min.phi).toBeCloseTo(29.07, 1);
    // At the page's 70°: 20.3 with the renderer's g³ (21.3 with straight paths), 55 bolometric (59).
    const at70 = bentBeamingContrast(ISCO, 70);
    expect(at70.contrast).toBeCloseTo(20.29, 2);
    expect(bentBeamingContrast(ISCO, 70, 4).contrast).toBeCloseTo(55.3, 1);
    expect(beamingContrast(ISCO, 70)).toBeCloseTo(21.31, 2);
    expect(beamingContrast(ISCO, 70, 4)).toBeCloseTo(59.1, 1);
    expect(at70.max.phi).toBeGreaterThan(200);
    // Face-on the bending matters little: the two agree to a couple of percent at 5°.
    expect(bentBeamingContrast(ISCO, 5).contrast / beamingContrast(ISCO, 5)).toBeCloseTo(1, 1);
  });

  it('finds an image for every point of the ring at every inclination, the tangential ray included', () => {
    // The page asks at any slider inclination; a ray leaving the ring tangentially sits where the
    // outward and the inward branches meet, and rounding there must not throw.
    for (let inclination = 5; inclination <= 90; inclination += 5) {
      for (let k = 0; k < 90; k++) {
        const { g } = bentRingShift(ISCO, inclination, (2 * Math.PI * k) / 90);
        expect(g).toBeGreaterThan(0.3);
        expect(g).toBeLessThan(1.5);
      }
      expect(() => bentBeamingContrast(ISCO, inclination)).not.toThrow();
    }
  });
});
