// The camera models, the shadow's angular radius and the disk redshift
// against the oracle's exact tables.
import { describe, expect, it } from 'vitest';
import {
  CAMERA_DEFAULTS, R_PHOTON, cameraBasis, cameraRay, coordinateToLocal, diskRedshift, dot, localToCoordinate,
  normalize, orbitalSpeed, orbitPosition, shadowAngularRadius,
} from './physics.js';
import { num, oracle } from './oracle.js';

const angleFromOutward = (position, d) => Math.acos(dot(normalize(position), normalize(d)));

describe('camera models', () => {
  it('maps the static observer’s angles by tan θ_local = √(1 − 1/r0) tan θ_coord', () => {
    for (const r0 of [1.2, 2, 6, 30]) {
      for (const theta of [0.3, 1.0, 1.6, 2.5]) {
        const local = [Math.cos(theta), Math.sin(theta), 0];
        const coord = localToCoordinate([r0, 0, 0], local);
        const thetaCoord = angleFromOutward([r0, 0, 0], coord);
        expect(Math.tan(theta)).toBeCloseTo(Math.sqrt(1 - 1 / r0) * Math.tan(thetaCoord), 12);
        const back = coordinateToLocal([r0, 0, 0], coord);
        for (let i = 0; i < 3; i++) expect(back[i]).toBeCloseTo(local[i], 12);
      }
    }
  });

  it('shoots the centre pixel at the target and counts pixels from the top-left at +0.5', () => {
    const camera = { position: [0, 0, 20], target: [0, 0, 0], up: [0, 1, 0], fov: 90, model: 'coordinate' };
    const centre = cameraRay(camera, 2, 2, 1, 1);
    expect(centre.direction).toEqual([0, 0, -1]);
    const topLeft = cameraRay(camera, 2, 2, 0.5, 0.5).direction;
    expect(topLeft[0]).toBeLessThan(0); // left is −x when looking down −z with +y up
    expect(topLeft[1]).toBeGreaterThan(0); // top is +y
    // fov 90°: the top edge of the image is 45° above the centre.
    const topEdge = cameraRay(camera, 1, 2, 0.5, 0).direction;
    expect(Math.atan2(topEdge[1], -topEdge[2])).toBeCloseTo(Math.PI / 4, 12);
  });

  it('leaves the radial pixel alone and tilts the others away from the hole, in the static model', () => {
    // Looking inward (θ > 90°), |tan θ_coord| = |tan θ_local| / √(1 − 1/r0) is larger: the
    // coordinate ray leans further from the hole, which is why the physical shadow is smaller.
    const camera = { ...CAMERA_DEFAULTS, position: [0, 0, 6], model: 'static' };
    expect(cameraRay(camera, 3, 3, 1.5, 1.5).direction).toEqual([0, 0, -1]);
    const local = cameraRay({ ...camera, model: 'coordinate' }, 9, 9, 8.5, 4.5).direction;
    const coord = cameraRay(camera, 9, 9, 8.5, 4.5).direction;
    const thetaLocal = angleFromOutward([0, 0, 6], local);
    const thetaCoord = angleFromOutward([0, 0, 6], coord);
    expect(thetaCoord).toBeLessThan(thetaLocal);
    expect(Math.tan(thetaLocal)).toBeCloseTo(Math.sqrt(1 - 1 / 6) * Math.tan(thetaCoord), 12);
  });

  it('puts the default camera 20 rs out, 5° above the disk', () => {
    expect(Math.hypot(...CAMERA_DEFAULTS.position)).toBeCloseTo(20, 12);
    expect(orbitPosition(20, 85)[1]).toBeCloseTo(20 * Math.cos((85 * Math.PI) / 180), 12);
  });

  it('refuses a camera basis that cannot exist', () => {
    expect(() => cameraBasis({ position: [0, 10, 0], target: [0, 0, 0], up: [0, 1, 0] })).toThrow(/parallel to the view/);
    expect(() => cameraBasis({ position: [0, 0, 5], target: [0, 0, 5] })).toThrow(/must differ/);
    expect(() => cameraBasis({ position: [0, NaN, 5] })).toThrow(/camera.position/);
  });
});

describe('shadow angular radius', () => {
  it.each(oracle.capture_escape.critical_angles.map((c) => [c.r0, c]))('r0 = %s matches both conventions', (r0, c) => {
    // Inside the photon sphere the oracle gives the escape cone about the outward radial.
    const toShadow = (halfAngle) => (r0 < R_PHOTON ? Math.PI - halfAngle : halfAngle);
    expect(shadowAngularRadius(r0, 'static')).toBeCloseTo(toShadow(num(c.half_angle_local)), 12);
    expect(shadowAngularRadius(r0, 'coordinate')).toBeCloseTo(toShadow(num(c.half_angle_coord)), 12);
  });

  it('is 8% larger at r0 = 6 for the coordinate camera than for the physical one', () => {
    expect(shadowAngularRadius(6, 'coordinate') / shadowAngularRadius(6, 'static')).toBeCloseTo(1.08, 2);
  });

  it('refuses a camera inside the horizon', () => {
    expect(() => shadowAngularRadius(0.9)).toThrow(/horizon/);
  });
});

describe('disk redshift g', () => {
  // A photon at disk radius r with λ = L_z/E: its local direction n = s φ̂ + √(1 − s²) ŷ has
  // λ = r s / √(1 − 1/r); the traced ray runs the other way, and with no radial part
  // its coordinate and local directions agree.
  const rayFor = (r, lam) => {
    const s = (lam * Math.sqrt(1 - 1 / r)) / r;
    const point = [r, 0, 0];
    const phiHat = [0, 0, -1]; // ŷ × x̂
    const n = [phiHat[0] * s, Math.sqrt(Math.max(0, 1 - s * s)), phiHat[2] * s]; // s = 1 ± round-off at λmax
    return { point, ray: n.map((x) => -x) };
  };

  it.each(oracle.redshift.grid_g_inf.map((c) => [c.r, c.lam_over_bmax, c]))('r = %s, λ/λmax = %s', (r, _, c) => {
    const { point, ray } = rayFor(r, num(c.lam));
    expect(diskRedshift(point, ray, Infinity)).toBeCloseTo(num(c.g_inf), 12);
  });

  it('has the oracle’s face-on and edge-on values at the ISCO for static cameras', () => {
    const faceOn = oracle.redshift.face_on_static_camera;
    const edgeOn = oracle.redshift.edge_on_static_camera;
    const lamMax = num(oracle.redshift.edge_on_observer_at_infinity.lam_extreme);
    for (const rObs of Object.keys(faceOn)) {
      const face = rayFor(3, 0);
      expect(diskRedshift(face.point, face.ray, Number(rObs))).toBeCloseTo(num(faceOn[rObs]), 12);
      const max = rayFor(3, lamMax);
      const min = rayFor(3, -lamMax);
      expect(diskRedshift(max.point, max.ray, Number(rObs))).toBeCloseTo(num(edgeOn[rObs].g_max), 12);
      expect(diskRedshift(min.point, min.ray, Number(rObs))).toBeCloseTo(num(edgeOn[rObs].g_min), 12);
    }
  });

  it('gives the gas at the ISCO half the speed of light', () => {
    expect(orbitalSpeed(3)).toBeCloseTo(num(oracle.redshift.orbital_speed_static_frame_at_3), 14);
  });
});
