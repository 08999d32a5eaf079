// in:   a resolved scene (resolveScene), an image's size, a pixel (from the top-left, centres at +0.5)
// out:  { fate, steps, direction, crossings, crossedDisk, shift, g, march }
// twin: tracePixel in shaders/trace.glsl (and the outputs of main.frag)
//
// One pixel's ray, from the camera to its fate: the CPU twin of
// shaders/trace.glsl (tracePixel), for every camera model, motion and spin.
//
// The march is chosen as the shader's preprocessor chooses it: straight rays
// without lensing, else the spin's (the Kerr march for a spinning hole, the
// preset's Schwarzschild march at rest: plane or Verlet, with the fate guard
// where the preset asks for it, in traceRay). Every CPU caller that takes a
// pixel to its ray (the step estimate, the bench, the figures, the twin tests)
// goes through here, so that none of them makes choices of its own.

import { cameraRay } from './camera.js';
import { traceRay } from './integrator.js';
import { kerrDiskRedshift, kerrPhoton, marchKerr } from './kerrMarch.js';
import { lookupRay } from './rayTable.js';
import { diskRedshiftParts } from './redshift.js';

/** True when a crossing lies on the annulus of `disk` (the fate output's green bit). */
const onAnnulus = (disk) => (c) => c.r >= disk.inner && c.r <= disk.outer;

/**
 * g at a crossing as the 'shift' output writes it (twin: diskRedshift in
 * redshift.glsl), each part only where its effect is on: the gravitational
 * part, and the Doppler part with the camera's own factor `shift`.
 */
export function crossingShift(scene, crossing, shift, photon) {
  const { gravitationalRedshift, doppler } = scene.options.effects;
  if (scene.kerr) {
    return kerrDiskRedshift(crossing.r, scene.spin, photon.xi, photon.Ecam, { gravitational: gravitationalRedshift, doppler }) * (doppler ? shift : 1);
  }
  // The gas's parts as seen from far away; the camera's gravitational share is the scene's (1 inside the horizon: rain.js).
  const parts = diskRedshiftParts(crossing.point, crossing.direction);
  return (gravitationalRedshift ? parts.gravitational * scene.observerFactorInv : 1) * (doppler ? parts.doppler * shift : 1);
}

/**
 * The ray the camera of `scene` receives from the direction `local` (in its
 * own frame, after any aberration: cameraRay's `direction`), with the camera's
 * factor `shift`. Returns { fate: 'escaped' | 'horizon' | 'undecided', steps,
 * direction (unit, at infinity; null unless escaped), crossings (every
 * crossing of the plane y = 0, [{ r, point, direction }]), crossedDisk (one
 * lies on the annulus of a disk that is on), shift, g (at the first crossing
 * on the annulus, the camera's motion included; null where none), march (what
 * the march itself returned; `record: true` keeps a Schwarzschild march's
 * path in it) }. For a fan of rays that are not pixels (the accuracy
 * figure's); tracePixel is the pixel's. `table`: the camera radius's ray
 * table (rayTable.js; twin: GEOMETRY_TABLE), which takes the ray where it
 * serves it in place of the Schwarzschild march (steps 0), as the split
 * frame's geometry pass does for a dragged camera.
 */
export function traceDirection(scene, local, shift = 1, { record = false, invB2, table = null } = {}) {
  const lensing = scene.options.effects.lensing;
  let march;
  let fate;
  let sky;
  let crossings;
  let photon = null;
  // The table's ray where it serves one (null: march); a recorded path is the march's alone.
  const tabled = table && lensing && !scene.kerr && !record ? lookupRay(table, scene.camera.position, local) : null;
  if (scene.kerr && lensing) {
    march = marchKerr(scene.kerr, local, scene.quality);
    ({ fate, crossings } = march);
    sky = fate === 'escaped' ? march.direction : null;
    photon = march;
  } else if (tabled) {
    march = { ...tabled, steps: 0 };
    ({ fate, skyDirection: sky, diskCrossings: crossings } = march);
  } else {
    march = traceRay(scene.camera.position, local, { quality: scene.quality, disk: scene.disk, lensing, record, invB2 });
    fate = march.fate;
    sky = march.skyDirection;
    crossings = march.diskCrossings;
    if (scene.kerr) photon = kerrPhoton(scene.kerr, local); // straight rays by a spinning hole: g needs the photon's ξ and E_cam
  }
  const hit = scene.disk ? crossings.find(onAnnulus(scene.disk)) : undefined;
  return {
    fate,
    steps: march.steps,
    direction: sky,
    crossings,
    crossedDisk: hit !== undefined,
    shift,
    g: hit ? crossingShift(scene, hit, shift, photon) : null,
    march,
  };
}

/**
 * The ray of pixel (px, py) of a width×height image of `scene` (twin:
 * tracePixel): the camera's ray through the pixel (cameraRay, for the
 * scene's camera model and motion), marched by traceDirection.
 */
export function tracePixel(scene, width, height, px, py, options) {
  const { direction, shift, dark, invB2 } = cameraRay(scene.camera, width, height, px, py);
  // The rain camera's pixels with E ≤ 0 see no sky of ours (rain.js): the horizon's class, unmarched.
  if (dark) return { fate: 'horizon', steps: 0, direction: null, crossings: [], crossedDisk: false, shift, g: null, march: null };
  return traceDirection(scene, direction, shift, { ...options, invB2 });
}

/** Every pixel of a width×height image of `scene`, row by row from the top: tracePixel's results. */
export function traceImage(scene, width, height) {
  const pixels = [];
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) pixels.push(tracePixel(scene, width, height, x + 0.5, y + 0.5));
  }
  return pixels;
}

/** The fate output's bytes for one traced pixel (twin: main.frag's OUTPUT_FATE): R undecided, G crossed the annulus, B escaped. */
export const fateBytes = (trace) => [trace.fate === 'undecided' ? 255 : 0, trace.crossedDisk ? 255 : 0, trace.fate === 'escaped' ? 255 : 0, 255];
