// Types of 'interstellar-black-hole/physics': the renderer's CPU twin, pure
// ES modules with no DOM and no GL (src/physics/). Units: rs = 2M = 1, G = c = 1.

export type Vec3 = [number, number, number];
export type ReadonlyVec3 = readonly [number, number, number];

// Constants (src/physics/constants.js)
export const R_HORIZON: number;
export const MASS: number;
export const R_PHOTON: number;
export const B_CRIT: number;
export const R_ISCO: number;
export const ESCAPE_RADIUS: number;
export interface DiskParameters {
  /** Inner edge, rs (default the ISCO, 3). */
  inner: number;
  /** Outer edge, rs. */
  outer: number;
  /** Half-thickness of the volumetric slab, rs. */
  halfThickness: number;
  /** Temperature at the inner edge, K (with a spin: at 3 rs, the inner edge of a hole at rest). */
  temperature: number;
}
/** The disk as an option: inner null is the ISCO of the hole's spin (3 at spin 0). */
export interface DiskOptions extends Omit<DiskParameters, 'inner'> {
  inner: number | null;
}
export const DISK_DEFAULTS: Readonly<DiskParameters>;
export const DISK_TIME_SCALE: number;
export const SHEAR_PERIOD: number;
/** The disk noise's cells around the orbit, per unit of ln r, and its octaves. */
export const DISK_STREAK_CELLS: number;
export const DISK_RING_CELLS: number;
export const DISK_NOISE_OCTAVES: number;
export const DISK_AXIS: ReadonlyVec3;

// Quality presets (src/physics/presets.js)
export type PresetName = 'seed' | 'draft' | 'default' | 'high' | 'reference';
/** 'zamo': the locally non-rotating observer, the camera of a spinning hole (at spin 0 it is 'static'). */
export type CameraModel = 'static' | 'coordinate' | 'zamo';
export interface VerletRule {
  method?: 'verlet';
  stepFactor?: number;
  minStep?: number;
  maxStep?: number;
  diskStep?: number;
  maxSteps?: number;
  fateGuard?: boolean;
  cameraModel?: CameraModel;
  name?: string;
}
export interface PlaneRule {
  method: 'plane';
  stepFactor?: number;
  uFloor?: number;
  maxSteps?: number;
  fateGuard?: boolean;
  cameraModel?: CameraModel;
  name?: string;
}
/** A preset name, or an explicit step rule (missing parameters from the first preset of its method). */
export type Quality = PresetName | VerletRule | PlaneRule;
export interface ResolvedQuality {
  name: string;
  method: 'verlet' | 'plane';
  stepFactor: number;
  maxSteps: number;
  minStep?: number;
  maxStep?: number;
  diskStep?: number;
  uFloor?: number;
  cameraModel: CameraModel;
  fateGuard: boolean;
}
export const QUALITY_PRESETS: Readonly<Record<PresetName, Readonly<ResolvedQuality>>>;
export const PRESET_NAMES: readonly PresetName[];
export function resolveQuality(quality?: Quality): ResolvedQuality;

// The march (src/physics/integrator.js)
export type Fate = 'horizon' | 'escaped' | 'undecided';
export interface DiskCrossing {
  point: Vec3;
  r: number;
  direction: Vec3;
}
export interface TraceOptions {
  quality?: Quality;
  /** Disk parameters for the Verlet march's refined steps; null: no disk. */
  disk?: Partial<DiskParameters> | null | false;
  escapeRadius?: number;
  maxSteps?: number;
  /** Keep the path's points. */
  record?: boolean;
  /** false: a straight ray (the renderer's lensing switch off). */
  lensing?: boolean;
}
export interface Trace {
  fate: Fate;
  steps: number;
  position: Vec3;
  direction: Vec3;
  velocity: Vec3;
  /** The direction at infinity of an escaped ray; null otherwise. */
  skyDirection: Vec3 | null;
  diskCrossings: DiskCrossing[];
  path?: Vec3[];
  /** Angular momentum |x × v̂|. */
  h: number;
  /** Impact parameter. */
  b: number;
}
export function traceRay(origin: ReadonlyVec3, direction: ReadonlyVec3, options?: TraceOptions): Trace;
export function accel(p: ReadonlyVec3, h2: number): Vec3;
export function stepSize(p: ReadonlyVec3, rule: ResolvedQuality, disk: DiskParameters | null): number;
export function insideDiskSlab(p: ReadonlyVec3, disk: DiskParameters | null): boolean;
export function distanceToSphere(p: ReadonlyVec3, d: ReadonlyVec3, R: number): number | null;
export function enterSphere(p: ReadonlyVec3, v: ReadonlyVec3, h2: number, r0: number): Vec3;
export function exactFate(r0: number, inward: boolean, b: number): 'horizon' | 'escaped';
export function impactParameter(origin: ReadonlyVec3, direction: ReadonlyVec3): { h2: number; b: number };
export function crossesDiskAnnulus(trace: Trace, disk?: DiskParameters): boolean;

// The orbit view and the camera (src/physics/orbit.js, camera.js)
export interface Orbit {
  /** rs from the hole. */
  distance: number;
  /** Degrees from the disk's axis (+y); 90 is edge-on. */
  inclination: number;
  /** Degrees about the axis, from +z towards +x. */
  azimuth: number;
}
export const ORBIT_DEFAULTS: Readonly<Orbit>;
export const ORBIT_LIMITS: Readonly<{ distance: Readonly<{ min: number; max: number }>; inclination: Readonly<{ min: number; max: number }> }>;
/** `minDistance`: the nearest the camera may come (nearestDistance of its motion); ORBIT_LIMITS' by default. */
export function clampOrbit(orbit: Orbit, minDistance?: number): Orbit;
/** The nearest an orbit view's camera with this motion may come: 1.05, or for 'fall' (which goes on inside the horizon) RAIN_FLOOR. */
export function nearestDistance(motion: CameraMotion): number;
export function orbitPosition(distance: number, inclination: number, azimuth?: number): Vec3;
export function orbitOf(position: ReadonlyVec3): Orbit;
export interface Camera {
  position?: ReadonlyVec3;
  target?: ReadonlyVec3;
  up?: ReadonlyVec3;
  /** Vertical field of view, degrees in (0, 180). */
  fov?: number;
  model?: CameraModel;
}
export const CAMERA_MODELS: readonly CameraModel[];
export const CAMERA_DEFAULTS: Readonly<{ position: ReadonlyVec3; target: ReadonlyVec3; up: ReadonlyVec3; fov: number }>;
export function cameraBasis(camera: Camera): { forward: Vec3; right: Vec3; up: Vec3 };
export type CameraMotion = 'static' | 'orbit' | 'orbit-retrograde' | 'fall' | 'drop';
/** A camera that may move (the renderer's and the CPU twin's). */
export interface MovingCamera extends Camera {
  /** β measured by the static observer at the camera, |β| < 1. */
  velocity?: ReadonlyVec3 | null;
  /** A named motion; its velocity comes from motionVelocity. */
  motion?: CameraMotion;
}
export function cameraVelocity(camera: MovingCamera): Vec3;
/** `dark` and `invB2` come with the falling camera's rays (rain.js): a pixel that sees no sky of ours, and the ray's 1/b² for the march. */
export function cameraRay(camera: MovingCamera, width: number, height: number, px: number, py: number): { origin: Vec3; direction: Vec3; shift: number; dark?: boolean; invB2?: number };
export const CAMERA_MOTIONS: readonly CameraMotion[];
export function motionVelocity(motion: CameraMotion, position: ReadonlyVec3): Vec3;
export function fallSpeed(r: number): number;
/** Speed at r of a fall from rest at r0, as the static observer at r measures it. */
export function dropSpeed(r: number, r0: number): number;
export function checkVelocity(velocity: ReadonlyVec3): ReadonlyVec3;
export function aberrateToStatic(n: ReadonlyVec3, velocity: ReadonlyVec3): Vec3;
export function observerShift(n: ReadonlyVec3, velocity: ReadonlyVec3): number;
export function movingShadowRadius(psiStatic: number, beta: number): number;
/** The shadow's angular radius (rad) seen falling from rest at infinity, at the horizon: 2 arctan(rs/bc). */
/** The shadow of a camera at `position` moving at β: still a circle, { radius, centre (camera frame), hole (the hole's static direction as the camera sees it), rest }. */
export function movingShadowCircle(position: ReadonlyVec3, velocity: ReadonlyVec3, psiStatic: number): { radius: number; centre: Vec3; hole: Vec3; rest: number };
export function fallingShadowAtHorizon(): number;
/** The shadow's angular radius (rad) seen by a camera falling from rest at infinity as it passes r. */
export function fallingShadowRadius(r: number): number;
export function motionPath(motion: CameraMotion, start: ReadonlyVec3, tau: number, floor?: number): { position: Vec3; velocity: Vec3; done: boolean };
/** The falling camera's end: r = 0.05, inside the horizon. */
export const RAIN_FLOOR: number;
/** The river's speed √(rs/r) in Painlevé–Gullstrand coordinates (the fall's speed; above 1 inside the horizon). */
export function rainSpeed(r: number): number;
/** The falling camera's own time left at r until r = 0: (2/3) r^{3/2}, in rs/c. */
export function rainTimeLeft(r: number): number;
/** The ray the falling camera at `position` receives from `n` (its own frame): the march's coordinate direction, E/ε, b, 1/b², whether it rises traced back, ε/E, and whether it is dark (E ≤ 0). */
export function rainRay(position: ReadonlyVec3, n: ReadonlyVec3): { direction: Vec3; energy: number; b: number; invB2: number; outward: boolean; shift: number; dark: boolean };
/** The angular radius (rad), from straight down, of what the falling camera at r sees black: outside the horizon its shadow, inside the cap. */
export function rainShadowRadius(r: number): number;
/** ν_camera/ν_∞ of sky light reaching the falling camera at r from ψ (rad) off straight down: 1/(1 − v cos ψ). */
export function rainSkyShift(r: number, psi: number): number;
export function localToCoordinate(position: ReadonlyVec3, n: ReadonlyVec3): Vec3;
export function coordinateToLocal(position: ReadonlyVec3, d: ReadonlyVec3): Vec3;

// Redshift and the shadow (src/physics/redshift.js, shadow.js)
export function diskRedshift(point: ReadonlyVec3, rayDirection: ReadonlyVec3, observerRadius?: number): number;
/** g's two parts: the gravitational (with the camera's radius) and the Doppler (the gas's motion). */
export function diskRedshiftParts(point: ReadonlyVec3, rayDirection: ReadonlyVec3, observerRadius?: number): { gravitational: number; doppler: number };
export function orbitalSpeed(r: number): number;
export function observerFactor(observerRadius: number): number;
export function shadowAngularRadius(r0: number, model?: CameraModel): number;

// The exact reference (src/physics/exact.js, elliptic.js)
export function deflectionFromInfinity(b: number): number;
export function deflectionAtEpsilon(eps: number): number;
export function closestApproach(eps: number): number;
export function turningRoots(eps: number): { uA: number; uT: number; uB: number; gapTB: number };
export function sweep(eps: number, y: number, x: number): number;
export interface ExactRay {
  fate: 'escape' | 'capture';
  turningRadius: number | null;
  phiTotal: number;
  legs: { from: number; to: number; phiFrom: number; phiTo: number }[];
  phiAtRadius(r1: number): number;
  velocityDirectionAt(r1: number): number;
  radiusAtPhi(phi: number): number | null;
}
export function exactRay(ray: { r0: number; b?: number; eps?: number; sr: 1 | -1 }): ExactRay;
export function carlsonRF(x: number, y: number, z: number): number;
export function ellipticKc(oneMinusM: number): number;
export function ellipticF(zeta: number, m: number): number;

// Colour, packing, estimates, special relativity
export const PLANCK_T_MIN: number;
export const PLANCK_T_MAX: number;
export function planckChromaticity(T: number): Vec3;
export function acesTonemap(x: number): number;
export function srgbEncode(x: number): number;
export function encodeDirection(d: ReadonlyVec3): [number, number, number, number];
export function decodeDirection(r: number, g: number, b: number, a: number): Vec3;
export const SHIFT_RANGE: number;
export function encodeShift(g: number, crossed: boolean): [number, number, number, number];
export function decodeShift(r: number, g: number, b: number): { g: number; crossed: boolean };
export function estimateSteps(camera: Camera, quality: Quality, disk: Partial<DiskOptions> | null, cols?: number, rows?: number, spin?: number): { mean: number; max: number };
/** { mean, max } steps per ray over a cols×rows grid of a resolved scene (the CPU twin's, trace.js). */
export function estimateSceneSteps(scene: ResolvedScene, cols?: number, rows?: number): { mean: number; max: number };

// The CPU twin of shaders/trace.glsl (src/physics/trace.js): a pixel of a resolved scene to its ray's fate.
export interface PixelTrace {
  fate: 'escaped' | 'horizon' | 'undecided';
  steps: number;
  /** Unit direction at infinity; null unless escaped. */
  direction: Vec3 | null;
  /** Every crossing of the plane y = 0. */
  crossings: { r: number; point: Vec3; direction: Vec3 }[];
  /** A crossing lies on the annulus of a disk that is on (the fate output's green). */
  crossedDisk: boolean;
  /** The camera's factor ν_camera/ν_observer for this pixel's light (1 at rest). */
  shift: number;
  /** g at the first crossing on the annulus, as the 'shift' output writes it; null where none. */
  g: number | null;
  /** What the march itself returned (traceRay's or marchKerr's). */
  march: unknown;
}
export function tracePixel(scene: ResolvedScene, width: number, height: number, px: number, py: number, options?: { record?: boolean }): PixelTrace;
export function traceDirection(scene: ResolvedScene, local: ReadonlyVec3, shift?: number, options?: { record?: boolean }): PixelTrace;
export function traceImage(scene: ResolvedScene, width: number, height: number): PixelTrace[];
export function crossingShift(scene: ResolvedScene, crossing: { r: number; point: Vec3; direction: Vec3 }, shift: number, photon: { xi: number; Ecam: number } | null): number;
export function fateBytes(trace: PixelTrace): [number, number, number, number];
export function wavefronts(v: number, count: number, period?: number): { cx: number; cy: number; r: number; t: number }[];
export function aberrate(thetaSource: number, beta: number): { theta: number; doppler: number };

// The disk's shift split into its parts (src/physics/diskShift.js)
export interface RingShift {
  phi: number;
  g: number;
  gravitational: number;
  doppler: number;
}
export function towardsCamera(inclination: number): Vec3;
export function ringShift(r: number, inclination: number, phi: number): RingShift;
export function ringShifts(r: number, inclination: number, samples?: number): RingShift[];
export function beamingContrast(r: number, inclination: number, power?: number): number;
export function beamingContrastClosedForm(r: number, inclination: number, power?: number): number;
/** Degrees of inclination above which the Doppler part of g at r swings above one somewhere round the ring. */
export function dopplerSwingInclination(r: number): number;
export function thinDiskPeakRadius(inner: number): number;
export function thinDiskTemperature(r: number, inner: number): number;

// The scene: options, defaults, validation, resolution (src/physics/scene.js)
import type { BlackHoleOptions, EffectName, Effects, Output, ResolvedOptions } from './index.js';
export const DEFAULT_OPTIONS: Readonly<ResolvedOptions>;
export const EFFECT_DEFAULTS: Readonly<Effects>;
export const EFFECT_NAMES: readonly EffectName[];
export const OUTPUTS: readonly Output[];
export function mergeOptions(current: ResolvedOptions, partial?: BlackHoleOptions): ResolvedOptions;
export function validateOptions(options: ResolvedOptions): { quality: ResolvedQuality; cameraModel: CameraModel; basis: { forward: Vec3; right: Vec3; up: Vec3 }; r0: number };
export interface ResolvedScene {
  options: ResolvedOptions;
  quality: ResolvedQuality;
  cameraModel: CameraModel;
  camera: ResolvedOptions['camera'] & { model: CameraModel };
  basis: { forward: Vec3; right: Vec3; up: Vec3 };
  r0: number;
  spin: number;
  /** The ZAMO camera's Kerr constants (kerrCamera); null at spin 0. */
  kerr: KerrCamera | null;
  /** The disk's geometry, its inner edge resolved. */
  diskShape: Readonly<DiskParameters>;
  /** diskShape, or null when the disk effect is off. */
  disk: Readonly<DiskParameters> | null;
  /** 1/√(1 − 1/r0): the static camera's share of every g. */
  observerFactorInv: number;
}
export function resolveScene(partial?: BlackHoleOptions, base?: ResolvedOptions): ResolvedScene;

// A spinning (Kerr) hole (src/physics/kerr.js, kerrMarch.js, kerrRay.js).
// spin = a/M in (−1, 1), a = spin·M; the spin axis is +y; Boyer–Lindquist
// (r, θ, φ), θ from +y, φ from +x towards −z.
export function kerrHorizons(spin: number): { outer: number; inner: number };
export function kerrIscoRadii(spin: number): { prograde: number; retrograde: number };
/** The disk's inner edge: the ISCO of gas orbiting along +y. */
export function kerrDiskIsco(spin: number): number;
export function kerrPhotonOrbitRadii(spin: number): { prograde: number; retrograde: number };
/** The ZAMO at (r, θ): ω, ϖ, α. */
export function zamo(r: number, theta: number, spin: number): { omega: number; varpi: number; alpha: number };
export function keplerOmega(r: number, spin: number): number;
/** The circular orbit's speed through the ZAMO's frame at r, in c. */
export function circularOrbitSpeed(r: number, spin: number): number;
/** Energy per unit rest mass of gas on the circular equatorial orbit at r (BPT 1972): 1 − E is what gas radiates by the time it gets there. */
export function circularOrbitEnergy(r: number, spin: number): number;
/** Proper radial distance in the disk's plane from r1 out to r2 (both outside the outer horizon), in rs. */
export function properRadialDistance(r1: number, r2: number, spin?: number): number;
export function visiblePhotonShell(spin: number, thetaO: number): [number, number];
/** Bardeen's critical curve (the shadow's edge) seen from infinity at inclination θo: screen points in rs. */
export function criticalCurve(spin: number, thetaO: number, points?: number): { alpha: number; beta: number; r: number; psi: number }[];
export function boyerLindquist(position: ReadonlyVec3, spin: number): { r: number; theta: number; phi: number };
export function renderPoint(r: number, theta: number, phi: number, spin: number): Vec3;
export interface KerrCamera {
  spin: number;
  a: number;
  r: number;
  theta: number;
  phi: number;
  omega: number;
  varpi: number;
  alpha: number;
  axisFactor: number;
  sqrtSigma: number;
  sqrtSigmaDelta: number;
  axes: { r: Vec3; theta: Vec3; phi: Vec3 };
  uHorizon: number;
  uCapture: number;
}
/** The ZAMO camera at a renderer position (the Kerr march's constants). */
export function kerrCamera(spin: number, position: ReadonlyVec3): KerrCamera;
export interface KerrMarch {
  fate: 'escaped' | 'horizon' | 'undecided';
  steps: number;
  /** Unit direction at infinity (escaped rays). */
  direction?: Vec3;
  crossings: { r: number; phi: number; point: Vec3; direction: Vec3 }[];
  xi: number;
  eta: number;
  Ecam: number;
  sweep: number;
}
/** The renderer's Kerr march (the GLSL twin's JS side) for the pixel direction `local` of the ZAMO camera. */
export function marchKerr(camera: KerrCamera, local: ReadonlyVec3, rule: ResolvedQuality, options?: { maxSteps?: number }): KerrMarch;
/** g = ν_camera/ν_gas for the disk's gas at BL radius r, for the photon (ξ, E_cam). */
export function kerrDiskRedshift(r: number, spin: number, xi: number, Ecam: number, parts?: { gravitational?: boolean; doppler?: boolean }): number;
/** The double-precision reference: adaptive Dormand–Prince in Mino time, from a ZAMO camera at (r0, θ0) along the tetrad direction n. */
export function traceKerrRay(spin: number, r0: number, theta0: number, n: ReadonlyVec3, options?: { tolerance?: number; maxSteps?: number }): {
  fate: 'escape' | 'capture' | 'undecided';
  thetaInf: number | null;
  phiInf: number | null;
  crossings: { r: number; phi: number; g: number }[];
  xi: number;
  eta: number;
  Ecam: number;
  steps: number;
};

// The symmetry about the spin axis the split frame reuses (src/physics/symmetry.js).
export interface AxialTurn { angle: number; cos: number; sin: number }
export interface TurnedCamera { position: ReadonlyVec3; basis: { forward: ReadonlyVec3; right: ReadonlyVec3; up: ReadonlyVec3 }; velocity: ReadonlyVec3 }
export const NO_TURN: Readonly<AxialTurn>;
/** The turn about +y that takes camera `from` to camera `to`, or null when none does (to `tolerance`, relative). */
export function axialTurn(from: TurnedCamera, to: TurnedCamera, tolerance?: number): AxialTurn | null;
/** v turned about +y by `turn`. */
export function turnAbout(v: ReadonlyVec3, turn: { cos: number; sin: number }): Vec3;

// The disk's g seen from far away with the light bent (src/physics/bentShift.js).
/** The direct image of a point of the disk plane seen from far away along `toCamera`: its b, branch and the photon's direction there. */
export function directImage(point: ReadonlyVec3, toCamera: ReadonlyVec3): { b: number; outward: boolean; n: Vec3 };
/** g at azimuth φ (rad) on the ring of radius r seen at `inclination` (degrees), and its parts. */
export function bentRingShift(r: number, inclination: number, phi: number): { phi: number; b: number; g: number; gravitational: number; doppler: number };
/** (g_max/g_min)^power on the ring of radius r, with where the extremes sit (φ in degrees). */
export function bentBeamingContrast(r: number, inclination: number, power?: number, samples?: number): { contrast: number; max: { phi: number; g: number }; min: { phi: number; g: number } };
