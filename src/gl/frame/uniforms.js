// A resolved scene → the values of shaders/uniforms.glsl for one frame: what
// changes without recompiling. Pure: the renderer calls it once a frame.

import { shearClocks } from './shear.js';

/**
 * The uniforms of a resolved step rule (shaders/uniforms.glsl): its numbers change no program, so
 * that a reader choosing another preset of the same march waits for no compile.
 */
export function stepUniforms(quality) {
  const common = { uStepFactor: quality.stepFactor, uMaxSteps: quality.maxSteps };
  if (quality.method === 'plane') return { ...common, uStepFloor: quality.uFloor };
  return { ...common, uMinStep: quality.minStep, uMaxStep: quality.maxStep, uDiskStep: quality.diskStep };
}

/** The Kerr camera's uniforms from the scene's kerrCamera constants. */
const kerrUniforms = (k) => ({
  uKerrA: k.a,
  uKerrAxes: [...k.axes.r, ...k.axes.theta, ...k.axes.phi],
  uKerrZamo: [k.omega, k.varpi, k.alpha, k.axisFactor],
  uKerrMetric: [k.sqrtSigma, k.sqrtSigmaDelta, Math.cos(k.theta), 1 / k.r],
  uKerrLimits: [k.uHorizon, k.uCapture],
});

/** The uniforms of `scene` drawn at width×height, `seconds` into the disk's clock. */
export function sceneUniforms(scene, width, height, seconds) {
  const { camera, exposure } = scene.options;
  const disk = scene.diskShape;
  const tanHalfFov = Math.tan((camera.fov * Math.PI) / 360);
  const shear = shearClocks(seconds);
  return {
    uResolution: [width, height],
    uCameraPosition: camera.position,
    uCameraForward: scene.basis.forward,
    uCameraRight: scene.basis.right,
    uCameraUp: scene.basis.up,
    uTanHalfFov: tanHalfFov,
    uPixelAngle: (2 * tanHalfFov) / height,
    uExposure: exposure,
    uObserverFactorInv: scene.observerFactorInv,
    uCameraVelocity: scene.velocity,
    uDiskInner: disk.inner,
    uDiskOuter: disk.outer,
    uDiskHalfThickness: disk.halfThickness,
    uDiskTemperature: disk.temperature,
    uShearTime: shear.times,
    uShearWeight: shear.weights,
    ...stepUniforms(scene.quality),
    ...(scene.kerr ? kerrUniforms(scene.kerr) : {}),
  };
}
