// Types of 'interstellar-black-hole': createBlackHole, its options and
// handle, the errors, the option tables, and <black-hole-view>.

import type { CameraMotion, CameraModel, DiskOptions, MovingCamera, PresetName, Quality, ResolvedQuality, ReadonlyVec3 } from './physics.js';

export type { Camera, CameraModel, CameraMotion, DiskOptions, DiskParameters, MovingCamera, PresetName, Quality, ReadonlyVec3 } from './physics.js';

export type EffectName =
  | 'lensing'
  | 'disk'
  | 'diskVolume'
  | 'diskAnimation'
  | 'doppler'
  | 'beaming'
  | 'gravitationalRedshift'
  | 'stars'
  | 'galaxy'
  | 'skyShift'
  | 'tonemap';
export type Effects = Record<EffectName, boolean>;
export type Output = 'color' | 'fate' | 'direction' | 'shift';

export interface BlackHoleOptions {
  /** rs = 1 units, hole at the origin, y up; `velocity` (β; with a spin, measured by the ZAMO) or a named `motion` (a hole at rest only) moves it. */
  camera?: MovingCamera;
  quality?: Quality;
  /** Switches to change; the rest keep their defaults (or current values in set()). */
  effects?: Partial<Effects>;
  disk?: Partial<DiskOptions>;
  /** The hole's spin a/M in (−1, 1); negative: it turns against the disk. 0 (default): Schwarzschild, and none of the Kerr code is compiled. */
  spin?: number;
  /** Seconds: a number freezes the disk's animation there, null runs the clock. */
  time?: number | null;
  /** Before the ACES tonemap, in (0, 1e6). */
  exposure?: number;
  output?: Output;
  /** null: draw at the canvas's own size; a number: its CSS size × this. */
  pixelRatio?: number | null;
  /** The disk's and the galactic band's noise baked into textures once (default) or hashed per lookup. */
  textures?: Textures;
  /** 'auto': geometry and shading passes where the scene and browser allow; 'single': one pass. */
  passes?: Passes;
  /** Extra rays at edges (the shadow's rim, the disk's edges, the ring's images); needs the split passes. */
  antialias?: boolean;
  /**
   * true (the default): a frame after a camera move reuses what it can instead of marching every ray:
   * the stored rays turned (a turn about the spin axis), or a Schwarzschild camera's rays looked up in
   * its radius's ray table; false: every such frame marches every ray (the reference they are tested against).
   */
  reuse?: boolean;
  /** ms: advance() and start() cut a frame into slices of about this much GPU work; null: whole frames. */
  frameBudget?: number | null;
  /** MiB of GPU memory this renderer may hold (its targets and textures), default 256; above it the geometry pass marches at a reduced internal scale. */
  memoryBudget?: number | null;
  /** The sky behind the hole: which stars, which Milky Way, and how the catalogue sits on the renderer's axes. */
  sky?: Partial<SkyOptions>;
}
/** 'filtered': baked, the disk's texture read over each pixel's footprint (split frames on float targets). */
export type Textures = 'baked' | 'filtered' | 'procedural';

/** A star of a user's own sky, in the renderer's axes (y the disk's axis); the orientation never turns it. */
export interface SkyStar {
  /** Towards the star; any length but zero. */
  direction: readonly [number, number, number];
  /** V magnitude: the flux is 10^(−0.4 (m − 4)) in the renderer's linear units. */
  magnitude: number;
  /** Kelvin, > 0: its colour, through the Planck code the disk's gas uses. */
  temperature: number;
}
export type SkyOrientation = 'galactic' | 'equatorial' | readonly (readonly number[])[];
export interface SkyOptions {
  /** 'catalog' (default): Hipparcos to magnitude 8 (d3-celestial), loaded lazily from beside the renderer; 'procedural'; or a list. */
  stars: 'catalog' | 'procedural' | readonly SkyStar[];
  /** 'catalog' (default): the Milky Way's contours (d3-celestial); 'procedural': the invented band. */
  galaxy: 'catalog' | 'procedural';
  /** 'galactic' (default): the galactic plane on the disk's, the galactic centre behind the hole; 'equatorial': +y the north celestial pole, +x right ascension 0h; or a 3×3 rotation (rows), renderer = M · equatorial. */
  orientation: SkyOrientation;
}
export type Passes = 'auto' | 'single';

export interface ResolvedOptions {
  camera: MovingCamera & { position: ReadonlyVec3; target: ReadonlyVec3; up: ReadonlyVec3; fov: number };
  quality: Quality;
  effects: Readonly<Effects>;
  disk: Readonly<DiskOptions>;
  spin: number;
  time: number | null;
  exposure: number;
  output: Output;
  pixelRatio: number | null;
  textures: Textures;
  passes: Passes;
  antialias: boolean;
  reuse: boolean;
  frameBudget: number | null;
  memoryBudget: number | null;
  sky: Readonly<SkyOptions>;
}

export interface RendererStats {
  /** A one-off render() to completion, or the loop's smoothed frame interval, ms. */
  frameMs: number;
  /** The GPU's own time for a recent frame where a timer query exists, else null. */
  gpuMs: number | null;
  compileMs: number;
  programKey: string;
  quality: string;
  cameraModel: CameraModel | '';
  width: number;
  height: number;
  frames: number;
  contextLost: boolean;
  /** 'split': a geometry pass (run when the geometry changes) and shading passes; 'single': one pass. */
  path: 'split' | 'single' | '';
  /** Why the frame is drawn in one pass (the preset, the output, the browser), or null. */
  pathReason: string | null;
  /**
   * How the last frame started was made: 'march' (every ray marched: the geometry pass, or one pass),
   * 'rotated' (the stored rays turned about the spin axis, the camera having turned about it),
   * 'table' (a Schwarzschild camera's rays looked up in its radius's ray table, those it leaves marched),
   * 'reshade' (the stored rays as they are).
   */
  frameKind: 'march' | 'rotated' | 'table' | 'reshade' | '';
  /**
   * GPU memory, in bytes, held by the renderer's own render targets and textures when the last frame
   * was shown (the split frame's geometry targets, a sliced frame's offscreen picture, the baked
   * textures); the canvas's drawing buffer and the programs are not counted.
   */
  bytesHeld: number;
  /** Under <black-hole-view>: the bytes of the baked textures the page's views share (counted once for the page); 0 on a canvas of its own. */
  sharedBytes: number;
  /** The geometry pass's internal scale: 1, or less where the memory budget asks (the picture is upsampled edge-aware; edges are marched at full scale). */
  internalScale: number;
  /** Geometry, sky, shading and rays passes completed so far (the rays pass is skipped where no pixel needs rays). */
  geometryPasses: number;
  skyPasses: number;
  shadingPasses: number;
  raysPasses: number;
  /** Submissions that made the last frame shown (1 unless it was sliced to fit the frame budget). */
  slices: number;
  /** Whether the last frame had antialiased edges. */
  antialias: boolean;
  /** What the stars are: the catalogue, 'loading' while it loads (the frames draw without it), 'unavailable' if it could not be loaded, or the procedural field or a list. */
  sky: 'catalog' | 'loading' | 'unavailable' | 'procedural' | 'list' | '';
  /** Why the catalogue is unavailable, or null. */
  skyError: string | null;
  /** How many stars the last frame drew from. */
  stars: number;
}

export interface Pixels {
  width: number;
  height: number;
  data: Uint8Array;
}

export interface BlackHole {
  /** Resolves once the program the current options need is compiled and linked; rejects with a ShaderCompileError. */
  readonly ready: Promise<BlackHole>;
  readonly options: Readonly<ResolvedOptions>;
  readonly stats: Readonly<RendererStats>;
  /** The WebGL2 context it draws with: the canvas's own, or for a <black-hole-view> the page's, shared by every view. */
  readonly gl: WebGL2RenderingContext;
  /** The canvas its frames are shown on (a <black-hole-view>'s own, not gl.canvas). */
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** The short key of the program the current options ask for. */
  readonly programKey: string;
  /** The complete sources of that program (define header included). */
  readonly source: { vertex: string; fragment: string };
  /** Changes some options; throws (changing nothing) on bad input. */
  set(partial: BlackHoleOptions): BlackHole;
  /** Draws one frame now; false while the program compiles or the context is lost. */
  render(): boolean;
  /**
   * At most about `budgetMs` (default: the frameBudget option) of GPU work towards the next frame,
   * shown when complete; without a budget the same as render(). `pending`: there is more to draw
   * (a frame under way, or options set since the frame just shown began).
   */
  advance(budgetMs?: number | null): { presented: boolean; pending: boolean };
  /** The drawing buffer, top row first; with { antialias: true } a promise of the refined frame drawn now. */
  readPixels(): Pixels;
  readPixels(request: { antialias: true }): Promise<Pixels>;
  readPixels(request?: { antialias?: boolean }): Pixels | Promise<Pixels>;
  /** The current frame encoded by the canvas (PNG by default), at its full size; { antialias: true } refines its edges. */
  toBlob(type?: string, quality?: number, request?: { antialias?: boolean }): Promise<Blob>;
  start(): BlackHole;
  stop(): BlackHole;
  dispose(): void;
}

export function createBlackHole(canvas: HTMLCanvasElement | OffscreenCanvas, options?: BlackHoleOptions): BlackHole;

/** Thrown by createBlackHole when the browser offers no WebGL2 context. */
export class WebGLUnavailableError extends Error {
  name: 'WebGLUnavailableError';
}
/** A shader that failed to compile or link; `message` quotes the numbered source. */
export class ShaderCompileError extends Error {
  name: 'ShaderCompileError';
  stage: string;
  log: string;
}

export const DEFAULT_OPTIONS: Readonly<ResolvedOptions>;
/** The page's memory budget when nothing sets one, MiB. */
export const DEFAULT_MEMORY_BUDGET: number;
/** Page-wide settings for every <black-hole-view>: `memoryBudget` in MiB. Returns the settings in force. */
export function configure(settings?: { memoryBudget?: number }): { memoryBudget: number };
/** What the page's views hold on the GPU now: the budget (MiB), the bytes held in all, and of them the textures every view shares. */
export function memoryUsage(): { budget: number; bytes: number; shared: number };
export const EFFECT_NAMES: readonly EffectName[];
export const EFFECT_DEFAULTS: Readonly<Effects>;
export const OUTPUTS: readonly Output[];
export const PRESET_NAMES: readonly PresetName[];
export const QUALITY_PRESETS: Readonly<Record<PresetName, Readonly<ResolvedQuality>>>;

/** Defines <black-hole-view> (under another tag name if given); importing this module already has. */
export function defineBlackHoleView(name?: string): void;

export type Controls = 'cooperative' | 'greedy' | 'none';
export type ViewState = 'compiling' | 'ready' | 'error';

export interface CameraChangeDetail {
  distance: number;
  inclination: number;
  azimuth: number;
  /** 'user-interaction': the reader moved; 'none': the page changed an attribute or property; 'motion': play() moved it. */
  source: 'user-interaction' | 'none' | 'motion';
}
export interface ReadyDetail {
  programKey: string;
}

export interface BlackHoleViewEventMap extends HTMLElementEventMap {
  'load': CustomEvent<ReadyDetail>;
  'black-hole-ready': CustomEvent<ReadyDetail>;
  'camera-change': CustomEvent<CameraChangeDetail>;
  'black-hole-camera': CustomEvent<Omit<CameraChangeDetail, 'source'>>;
  'black-hole-error': CustomEvent<Error>;
  'motion-end': CustomEvent<{ distance: number }>;
  'black-hole-context-lost': CustomEvent<null>;
  'black-hole-context-restored': CustomEvent<null>;
}

/** <black-hole-view>: every attribute is also a property (README, "The element"). */
export interface BlackHoleViewElement extends HTMLElement {
  distance: number;
  inclination: number;
  azimuth: number;
  fov: number;
  quality: PresetName | string;
  cameraModel: CameraModel | null;
  /** Changes to the default effects: "-doppler -beaming", "none stars". */
  effects: string;
  exposure: number;
  time: number | null;
  diskOuter: number;
  /** The hole's spin a/M in (−1, 1). */
  spin: number;
  output: Output;
  pixelRatio: number | null;
  /** ms of GPU work per submission (frames that cost more are sliced); 0: whole frames. */
  frameBudget: number;
  /** MiB that every view of the page may hold together, from the first view that gives it unless configure() set it. */
  memoryBudget: number | null;
  /** Extra rays at the image's edges. */
  antialias: boolean;
  /** 'catalog' | 'procedural', or (by property only) a list of stars of your own. */
  skyStars: 'catalog' | 'procedural' | readonly SkyStar[];
  skyGalaxy: 'catalog' | 'procedural';
  /** 'galactic' | 'equatorial', or (by property only) a 3×3 rotation. */
  skyOrientation: SkyOrientation;
  controls: Controls;
  motion: CameraMotion;
  timeScale: number;
  /** Whether play() is running the camera along its path. */
  readonly playing: boolean;
  alt: string | null;
  readout: boolean;
  readonly state: ViewState | undefined;
  /** The renderer inside, once connected. */
  readonly renderer: BlackHole | null;
  /** The current frame as an image (PNG by default), at full resolution; { antialias: true } refines its edges. */
  toBlob(type?: string, quality?: number, request?: { antialias?: boolean }): Promise<Blob>;
  /** Runs the camera along its motion's path (an orbit; the fall through the horizon to r = 0.05; the drop to r = 1.05); a drag pauses it. */
  play(): void;
  pause(): void;
  addEventListener<K extends keyof BlackHoleViewEventMap>(type: K, listener: (this: BlackHoleViewElement, ev: BlackHoleViewEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof BlackHoleViewEventMap>(type: K, listener: (this: BlackHoleViewElement, ev: BlackHoleViewEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'black-hole-view': BlackHoleViewElement;
  }
}
