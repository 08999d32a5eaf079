// createBlackHole(canvas, options): the embeddable renderer. Full-screen
// passes of shaders/main.frag, specialised by a define header per scene, with
// compiled programs cached by that header. Uniform changes redraw; define
// changes recompile (or hit the cache). Where it can (src/gl/frame/split.js) a frame
// is a geometry pass into float targets, redone only when the geometry
// changes, and a shading pass; with a frame budget (advance(), the element)
// the work is cut into slices that each fit it. The passes themselves and
// what they draw with are src/gl/frame/frame.js's; where the picture goes (a
// canvas's own context, or a view on the page's shared one) src/gl/surface/'s.

import { sceneDefines } from './program/defines.js';
import { resolveScene } from '../physics/scene.js';
import { createProgramEntry } from './program/programEntry.js';
import { fragmentSource, vertexSource } from './program/shaderSource.js';
import { sceneUniforms, stepUniforms } from './frame/uniforms.js';
import { createGpuTimer } from './frame/gpuTimer.js';
import { STORED_RAYS, createFrameDrawer } from './frame/frame.js';
import { readbackMethods } from './frame/readback.js';
import { planScene } from './program/plan.js';
import { createSkyState } from './frame/skyState.js';
import { createStats, describeFrame } from './frame/stats.js';
import { createCanvasSurface } from './surface/canvasSurface.js';
import { createViewSurface } from './surface/viewSurface.js';
import { createHolding } from './frame/holding.js';

export { WebGLUnavailableError } from './surface/contextAttributes.js';

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

const checkCanvas = (canvas) => {
  if (!canvas || typeof canvas.getContext !== 'function') {
    throw new TypeError('createBlackHole: the first argument must be a <canvas> element');
  }
};

/** A renderer with a WebGL2 context of its own, on `canvas`. */
export const createBlackHole = (canvas, options = {}) => createRenderer(canvas, options, createCanvasSurface);

/** A renderer drawing with the page's one shared context, its frames shown on `canvas` (surface/viewSurface.js): the element's. */
export const createViewRenderer = (canvas, options = {}) => createRenderer(canvas, options, createViewSurface);

function createRenderer(canvas, options, createSurface) {
  checkCanvas(canvas);
  let scene = resolveScene(options); // bad options throw before a context is taken
  let opts = scene.options;
  const surface = createSurface(canvas, opts);
  const { gl } = surface;

  const stats = createStats();
  // Everything that lives on the GL context, made again after a context loss.
  let parallel;
  let cache;
  let timer;
  let drawer;
  let textures;
  let budget;
  let version = 0; // set() calls so far: a sliced frame shown after one is already out of date
  function createResources() {
    timer = createGpuTimer(gl);
    let flight;
    ({ cache, parallel, flight, textures, budget } = surface.resources());
    drawer = createFrameDrawer(gl, stats, { output: surface.output, flight, textures });
  }
  createResources();

  // Its targets under the context's memory budget, and the geometry pass's internal scale (frame/holding.js).
  const holding = createHolding(canvas, surface, stats, budget, { drawer: () => drawer, textures: () => textures, plan: () => current, options: () => opts });
  /** The internal scale the budget allows now; the plan follows it (its programs read the targets so). */
  function budgetScale() {
    if (holding.update()) current = null;
  }

  // A lost context (GPU reset, too many contexts) keeps its options: render()
  // draws nothing until the browser restores it, then everything is rebuilt.
  const onLost = (event) => {
    event.preventDefault(); // asks the browser to restore the context
    stats.contextLost = true;
  };
  const onRestored = () => {
    stats.contextLost = false;
    createResources();
    current = null;
  };
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  const clockStart = now();

  // The programs the options ask for, looked up (and compiled) only when a
  // frame or `ready` needs them: a burst of set() calls costs no compiles.
  let current = null;
  const program = () => (current && !current.evicted() ? current : (current = planFor(holding.scale < 1)));
  let loop = null;
  let disposed = false;

  const currentDefines = () => sceneDefines(scene, drawer.capabilities.floatTargets);

  // The real sky's stars and catalogue (loaded when a scene first asks for it: skyState.js).
  const sky = createSkyState(stats, () => {
    version += 1;
  });

  /** The passes of a frame of the current scene (program/plan.js), and `ready` for all of them and the sky's catalogue. */
  function planFor(scaled) {
    const plan = planScene(scene, drawer.capabilities, entryFor, scaled);
    plan.ready = Promise.all([...plan.entries.map((entry) => entry.ready), sky.ready(scene)]).then(() => renderer);
    plan.ready.catch(() => {});
    return plan;
  }

  /** The cached entry for `defines`, or a new one compiling in the background (programEntry.js). */
  function entryFor(defines, vertex = vertexSource()) {
    const cached = cache.get(defines.header);
    if (cached) return cached;
    // A program of the page's is shared: one view's dispose() does not end its compile.
    const isDisposed = surface.ownsPrograms ? () => disposed : () => false;
    const entry = createProgramEntry(gl, defines, vertex, { parallel, isDisposed, value: renderer });
    cache.set(defines.header, entry);
    return entry;
  }

  function resize() {
    if (opts.pixelRatio === null) return;
    const width = Math.max(1, Math.round(canvas.clientWidth * opts.pixelRatio));
    const height = Math.max(1, Math.round(canvas.clientHeight * opts.pixelRatio));
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
  }

  /** This frame's uniforms: the scene's, at the clock's time unless the options fix one. */
  const uniforms = (width, height) => sceneUniforms(scene, width, height, opts.time ?? (now() - clockStart) / 1000);

  /** The compiled plan, or false while compiling; throws a program's error. */
  function readyPlan() {
    resize();
    budgetScale();
    const plan = program();
    if (!plan.entries.every((entry) => entry.poll())) return false; // still compiling: the previous frame stays on screen
    for (const entry of plan.entries) if (entry.error) throw entry.error;
    return plan;
  }

  /** The frame the current options ask for, its textures baked and its geometry checked (frame.js). */
  function prepareFrame(plan) {
    const { width, height } = canvas;
    const { camera } = opts;
    const disk = scene.diskShape;
    const scale = plan.scaled ? holding.scale : 1;
    const texturesBefore = textures.bytes;
    const frame = drawer.prepare(plan, uniforms(width, height), width, height, disk, [camera.fov, disk.inner, disk.outer, scene.spin, scene.kerr !== null, stepUniforms(scene.quality)], { position: camera.position, basis: scene.basis, velocity: scene.velocity }, sky.input(scene), scale);
    describeFrame(stats, frame, scene, currentDefines().key);
    stats.internalScale = scale;
    holding.record(); // its targets and textures are made now, before the frame is shown
    // Textures this frame baked count towards the budget too: a scale they change is the next frame's.
    if (textures.bytes !== texturesBefore) budgetScale();
    return frame;
  }

  /** A frame is on the canvas. */
  const shownStats = (slicesShown) => {
    Object.assign(stats, { frames: stats.frames + 1, gpuMs: timer.lastMs, slices: slicesShown });
    holding.record();
  };

  /** A whole frame now, straight to the canvas. */
  function render() {
    if (disposed) throw new Error('createBlackHole: render() after dispose()');
    if (gl.isContextLost()) return false;
    const started = now();
    const plan = readyPlan();
    if (!plan) return false;
    drawer.abandon();
    const frame = prepareFrame(plan);
    timer.poll();
    const query = timer.begin();
    drawer.drawWhole(frame);
    timer.end(query);
    surface.present(frame.width, frame.height);
    // A one-off frame is timed to completion: reading one pixel waits for the
    // GPU (gl.finish() need not). The loop times frame intervals instead.
    if (!loop) surface.sync();
    shownStats(1);
    if (!loop) stats.frameMs = now() - started;
    return true;
  }

  /**
   * At most `budgetMs` (the frameBudget option unless given) of GPU work
   * towards the next frame (frame.js: whole if its learnt cost fits, else in
   * slices, shown when complete). Returns { presented, pending }: whether a
   * new frame is on the canvas now, and whether there is more to draw.
   */
  function advance(budgetMs = opts.frameBudget) {
    if (disposed) throw new Error('createBlackHole: advance() after dispose()');
    if (budgetMs === null || budgetMs === undefined) return { presented: render(), pending: false };
    if (gl.isContextLost()) return { presented: false, pending: false };
    const result = drawer.advance(budgetMs, version, () => {
      const plan = readyPlan();
      return plan ? prepareFrame(plan) : null;
    }, canvas.width, canvas.height);
    if (result.presented) {
      surface.present(canvas.width, canvas.height);
      shownStats(result.slices);
      stats.frameMs = result.frameMs;
    }
    return { presented: result.presented, pending: result.pending, work: result.work };
  }

  const renderer = {
    get ready() {
      if (disposed) return Promise.reject(new Error('createBlackHole: disposed'));
      budgetScale(); // at the canvas's present size
      return program().ready;
    },
    get options() {
      return opts;
    },
    stats,
    gl,
    /** The canvas the frames are shown on (under a shared context, not gl.canvas). */
    canvas,
    set(partial) {
      const resolved = resolveScene(partial, opts); // throws before anything changes
      scene = resolved;
      opts = resolved.options;
      surface.setBudget(opts.memoryBudget);
      current = null;
      version += 1;
      return renderer;
    },
    render,
    advance,
    /** The short key of the program the current options ask for ('default/static/color/lensing+disk+…'). */
    get programKey() {
      return currentDefines().key;
    },
    /** The complete sources of the program the current options ask for (define header included). */
    get source() {
      const { header } = currentDefines();
      return { vertex: vertexSource(), fragment: fragmentSource(header) };
    },
    [STORED_RAYS]: (target) => drawer.storedWords(target),
    // readPixels(request) and toBlob(type, quality, request): frame/readback.js.
    ...readbackMethods(() => renderer, render, surface),
    start() {
      if (loop || disposed) return renderer;
      let last = now();
      const tick = () => {
        if (!loop) return;
        advance();
        const t = now();
        stats.frameMs = stats.frameMs ? 0.9 * stats.frameMs + 0.1 * (t - last) : t - last;
        last = t;
        loop.id = requestAnimationFrame(tick);
      };
      loop = { id: requestAnimationFrame(tick) };
      return renderer;
    },
    stop() {
      if (loop) cancelAnimationFrame(loop.id);
      loop = null;
      return renderer;
    },
    dispose() {
      if (disposed) return;
      renderer.stop();
      disposed = true;
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      timer.dispose();
      drawer.dispose();
      holding.dispose();
      surface.dispose(); // a canvas of its own: its programs too
      current = null;
    },
  };
  budgetScale();
  program(); // start compiling the first program now
  return renderer;
}
