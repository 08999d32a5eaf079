// The physics core: pure functions shared by the renderer's GLSL twin, the
// article's figures, the tests and the benchmark. No DOM, no GL.

export * from './constants.js';
export { QUALITY_PRESETS, PRESET_NAMES, resolveQuality } from './presets.js';
export { traceRay, accel, stepSize, insideDiskSlab, distanceToSphere, enterSphere, exactFate, impactParameter, crossesDiskAnnulus } from './integrator.js';
export { ORBIT_DEFAULTS, ORBIT_LIMITS, clampOrbit, nearestDistance, orbitOf, orbitPosition } from './orbit.js';
export { cameraRay, cameraBasis, cameraVelocity, localToCoordinate, coordinateToLocal, CAMERA_MODELS, CAMERA_DEFAULTS } from './camera.js';
export { diskRedshift, diskRedshiftParts, orbitalSpeed, observerFactor } from './redshift.js';
export { shadowAngularRadius } from './shadow.js';
export { deflectionFromInfinity, deflectionAtEpsilon, closestApproach, turningRoots, sweep, exactRay } from './exact.js';
export { carlsonRF, ellipticKc, ellipticF } from './elliptic.js';
export { planckChromaticity, acesTonemap, srgbEncode, PLANCK_T_MIN, PLANCK_T_MAX } from './color.js';
export { encodeDirection, decodeDirection, encodeShift, decodeShift, SHIFT_RANGE } from './encode.js';
export { estimateSteps, estimateSceneSteps } from './estimate.js';
export { tracePixel, traceDirection, traceImage, crossingShift, fateBytes } from './trace.js';
export { wavefronts, aberrate } from './doppler.js';
export { ringShift, ringShifts, beamingContrast, beamingContrastClosedForm, thinDiskPeakRadius, thinDiskTemperature, towardsCamera, dopplerSwingInclination } from './diskShift.js';
export { DEFAULT_OPTIONS, EFFECT_DEFAULTS, EFFECT_NAMES, OUTPUTS, mergeOptions, validateOptions, resolveScene } from './scene.js';
export { CAMERA_MOTIONS, fallSpeed, dropSpeed, motionPath, motionVelocity, checkVelocity, aberrateToStatic, observerShift, movingShadowRadius, movingShadowCircle, fallingShadowAtHorizon, fallingShadowRadius } from './motion.js';
export { kerrHorizons, kerrIscoRadii, kerrDiskIsco, kerrPhotonOrbitRadii, zamo, keplerOmega, circularOrbitSpeed, circularOrbitEnergy, properRadialDistance, visiblePhotonShell, criticalCurve, boyerLindquist, renderPoint } from './kerr.js';
export { NO_TURN, axialTurn, turnAbout } from './symmetry.js';
export { RAIN_FLOOR, rainSpeed, rainTimeLeft, rainRay, rainShadowRadius, rainSkyShift } from './rain.js';
export { bentBeamingContrast, bentRingShift, directImage } from './bentShift.js';
export { kerrCamera, marchKerr, kerrDiskRedshift } from './kerrMarch.js';
export { traceKerrRay } from './kerrRay.js';
