// createBlackHole(canvas, options): the embeddable renderer. Full-screen
// passes of shaders/main.frag, specialised by a define header per scene, with
// compiled programs cached by that header. Uniform changes redraw; define
// changes recompile (or hit the cache). Where it can (src/gl/split.js) a frame
// is a geometry pass into float targets, redone only when the geometry
// changes, and a shading pass; with a frame budget (advance(), the element)
// the work is cut into slices that each fit it (src/gl/slices.js).

import { createBufferInfoFromArrays, createProgramInfoFromProgram, setUniforms } from 'twgl.js';
import { sceneDefines } from './defines.js';
import { resolveScene } from '../physics/scene.js';
import { PROGRAM_CACHE_SIZE, createProgramCache, startProgram } from './program.js';
import { fragmentSource, raysVertexSource, vertexSource } from './shaderSource.js';
import { shearClocks } from './shear.js';
import { createGpuTimer } from './gpuTimer.js';
import { createDiskTexture } from './diskTexture.js';
import { createGalaxyTexture } from './galaxyTexture.js';
import { createGeometryTargets, singlePassReason, splitCapabilities, splitDefines } from './split.js';
import { createSliceScheduler } from './slices.js';
import { createFrameTarget, createRaysQuery } from './targets.js';

/** Thrown when the browser offers no WebGL2 context. */
export class WebGLUnavailableError extends Error {
  constructor() {
    super('WebGL2 is not available in this browser (or is disabled); the black hole renderer needs it.');
    this.name = 'WebGLUnavailableError';
  }
}

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());
const nextFrame = (fn) => (typeof requestAnimationFrame === 'function' ? requestAnimationFrame(fn) : setTimeout(fn, 16));

export function createBlackHole(canvas, options = {}) {
  if (!canvas || typeof canvas.getContext !== 'function') {
    throw new TypeError('createBlackHole: the first argument must be a <canvas> element');
  }
  let scene = resolveScene(options);
  let opts = scene.options;
  const gl = canvas.getContext('webgl2', {
    // An alpha channel the 'direction' output can use; colour frames write alpha = 1.
    alpha: true,
    premultipliedAlpha: false,
    antialias: false,
    depth: false,
    stencil: false,
    preserveDrawingBuffer: true, // readPixels() works at any time, and the last frame stays while a program compiles
    powerPreference: 'high-performance',
  });
  if (!gl) throw new WebGLUnavailableError();

  // Everything that lives on the GL context, made again after a context loss.
  let parallel;
  let cache;
  let bufferInfo;
  let vertexArray;
  let pointsArray; // no attributes: the rays pass's points come from gl_VertexID
  let timer;
  let diskNoise;
  let galaxyDust;
  let capabilities;
  let geometryTargets;
  let frameTarget; // where a sliced frame is drawn before it is shown
  let slices;
  let geometryKey = null; // what the geometry targets hold now
  let pending = null; // a sliced frame under way
  let version = 0; // set() calls so far: a sliced frame shown after one is already out of date
  // While the rays pass's occlusion query says no pixel of the geometry at hand needs rays, it is skipped.
  let raysQuery;
  const drawTriangle = () => {
    gl.bindVertexArray(vertexArray);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.bindVertexArray(null);
  };
  function createResources() {
    timer = createGpuTimer(gl);
    parallel = gl.getExtension('KHR_parallel_shader_compile');
    cache = createProgramCache(gl, PROGRAM_CACHE_SIZE);
    bufferInfo = createBufferInfoFromArrays(gl, { position: { numComponents: 2, data: [-1, -1, 3, -1, -1, 3] } });
    vertexArray = gl.createVertexArray();
    gl.bindVertexArray(vertexArray);
    gl.bindBuffer(gl.ARRAY_BUFFER, bufferInfo.attribs.position.buffer);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.bindVertexArray(null);
    pointsArray = gl.createVertexArray();
    diskNoise = createDiskTexture(gl, drawTriangle);
    galaxyDust = createGalaxyTexture(gl, drawTriangle);
    capabilities = splitCapabilities(gl);
    geometryTargets = createGeometryTargets(gl);
    frameTarget = createFrameTarget(gl);
    slices = createSliceScheduler(gl);
    geometryKey = null;
    pending = null;
    raysQuery = createRaysQuery(gl);
  }
  createResources();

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
  const syncPixel = new Uint8Array(4);
  // frameMs: a one-off render() to completion, the loop's smoothed frame interval, or
  // under advance() a sliced frame's time from its first slice to the canvas;
  // gpuMs: the GPU's own time for a recent frame where a timer query exists, else null;
  // path: 'split' (geometry + shading passes) or 'single', pathReason why single;
  // geometryPasses / shadingPasses / raysPasses: passes run so far; slices: submissions of the last frame shown.
  const stats = {
    frameMs: 0, gpuMs: null, compileMs: 0, programKey: '', quality: '', cameraModel: '', width: 0, height: 0, frames: 0, contextLost: false,
    path: '', pathReason: null, geometryPasses: 0, shadingPasses: 0, raysPasses: 0, slices: 0, antialias: false,
  };
  // The programs the options ask for, looked up (and compiled) only when a
  // frame or `ready` needs them: a burst of set() calls costs no compiles.
  let current = null;
  const program = () => (current ??= planFor());
  let loop = null;
  let disposed = false;

  const currentDefines = () => sceneDefines(scene);

  /** The passes of a frame of the current scene: { path, reason, entries, geometry?, shade?, single?, ready }. */
  function planFor() {
    const reason = singlePassReason(scene, capabilities);
    let plan;
    if (reason === null) {
      const defines = splitDefines(scene, capabilities.raysBlock);
      const geometry = entryFor(defines.geometry);
      const shade = entryFor(defines.shade);
      const rays = entryFor(defines.rays, raysVertexSource(defines.rays.header));
      plan = { path: 'split', reason, geometry, shade, rays, entries: [geometry, shade, rays] };
    } else {
      const single = entryFor(currentDefines());
      plan = { path: 'single', reason, single, entries: [single] };
    }
    plan.ready = Promise.all(plan.entries.map((entry) => entry.ready)).then(() => renderer);
    plan.ready.catch(() => {});
    return plan;
  }

  function entryFor(defines, vertex = vertexSource()) {
    const cached = cache.get(defines.header);
    if (cached) return cached;
    const started = now();
    const entry = { key: defines.key, header: defines.header, program: null, programInfo: null, error: null };
    const handle = startProgram(gl, vertex, fragmentSource(defines.header), parallel);
    const settle = () => {
      try {
        entry.program = handle.finish();
        entry.programInfo = createProgramInfoFromProgram(gl, entry.program);
        entry.compileMs = now() - started;
      } catch (error) {
        entry.error = error; // finish() has deleted the program already
        entry.program = null;
      }
    };
    entry.program = handle.program;
    entry.poll = () => {
      if (entry.programInfo || entry.error) return true;
      if (!handle.isDone()) return false;
      settle();
      return true;
    };
    entry.ready = new Promise((resolve, reject) => {
      const check = () => {
        if (disposed) return reject(new Error('createBlackHole: disposed before the program was ready'));
        if (!entry.poll()) return nextFrame(check);
        if (entry.error) return reject(entry.error);
        return resolve(renderer);
      };
      check();
    });
    entry.ready.catch(() => {}); // observed through renderer.ready; no unhandled rejection here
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

  function uniforms(width, height) {
    const { camera, disk } = opts;
    const tanHalfFov = Math.tan((camera.fov * Math.PI) / 360);
    const seconds = opts.time ?? (now() - clockStart) / 1000;
    const shear = shearClocks(seconds);
    return {
      uResolution: [width, height],
      uCameraPosition: camera.position,
      uCameraForward: scene.basis.forward,
      uCameraRight: scene.basis.right,
      uCameraUp: scene.basis.up,
      uTanHalfFov: tanHalfFov,
      uPixelAngle: (2 * tanHalfFov) / height,
      uExposure: opts.exposure,
      uObserverFactorInv: scene.observerFactorInv,
      uCameraVelocity: scene.velocity,
      uDiskInner: disk.inner,
      uDiskOuter: disk.outer,
      uDiskHalfThickness: disk.halfThickness,
      uDiskTemperature: disk.temperature,
      uShearTime: shear.times,
      uShearWeight: shear.weights,
    };
  }

  /** The compiled plan, or false while compiling; throws a program's error. */
  function readyPlan() {
    const plan = program();
    if (!plan.entries.every((entry) => entry.poll())) return false; // still compiling: the previous frame stays on screen
    for (const entry of plan.entries) if (entry.error) throw entry.error;
    return plan;
  }

  /** Everything a frame's passes read, fixed when the frame starts: { plan, uniforms, geometry (its key, or null if the targets hold it), width, height }. */
  function prepareFrame(plan) {
    resize();
    const { width, height } = canvas;
    const frameUniforms = uniforms(width, height);
    const shading = plan.shade ?? plan.single;
    if (shading.header.includes('#define DISK_TEXTURE_BAKED')) {
      const baked = diskNoise.update(opts.disk);
      frameUniforms.uDiskNoise = baked.texture;
      frameUniforms.uDiskNoiseRange = baked.range;
    }
    if (plan.entries.some((entry) => entry.header.includes('#define GALAXY_TEXTURE_BAKED'))) frameUniforms.uGalaxyDust = galaxyDust.update();
    let geometry = null;
    if (plan.path === 'split') {
      if (geometryTargets.ensure(width, height)) geometryKey = null;
      const { camera, disk } = opts;
      const key = JSON.stringify([plan.geometry.header, width, height, camera.position, scene.basis, camera.fov, scene.velocity, disk.inner, disk.outer]);
      if (key !== geometryKey) geometry = key;
      Object.assign(frameUniforms, geometryTargets.uniforms);
    }
    const frame = { plan, uniforms: frameUniforms, geometry, width, height };
    frameStats(frame);
    return frame;
  }

  /** The frame's passes in order: [kind, entry] ('geometry', 'shade', 'rays'; or 'single'). */
  function framePasses(frame) {
    const { plan } = frame;
    if (plan.path === 'single') return [['single', plan.single]];
    const skipRays = !frame.geometry && raysQuery.needed(`${geometryKey}|${plan.rays.header}`) === false;
    const shading = skipRays ? [['shade', plan.shade]] : [['shade', plan.shade], ['rays', plan.rays]];
    return frame.geometry ? [['geometry', plan.geometry], ...shading] : shading;
  }


  /** Draws rows [y0, y1) (counted from the bottom) of one pass; the picture goes to `target` (null: the canvas). */
  function drawPass(frame, kind, entry, y0, y1, target) {
    const { width, height } = frame;
    gl.bindFramebuffer(gl.FRAMEBUFFER, kind === 'geometry' ? geometryTargets.framebuffer : target);
    gl.viewport(0, 0, width, height);
    const whole = y0 === 0 && y1 === height;
    if (!whole) {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, y0, width, y1 - y0);
    }
    gl.useProgram(entry.program);
    setUniforms(entry.programInfo, frame.uniforms);
    if (kind === 'rays') {
      // One point per block of these rows; rays.vert keeps those that need rays.
      const block = capabilities.raysBlock;
      const across = Math.ceil(width / block);
      const first = Math.floor(y0 / block);
      // A whole pass over geometry not asked about yet asks whether any pixel needed rays.
      const ask = whole && raysQuery.begin(`${geometryKey}|${entry.header}`);
      gl.bindVertexArray(pointsArray);
      gl.drawArrays(gl.POINTS, first * across, (Math.ceil(y1 / block) - first) * across);
      gl.bindVertexArray(null);
      if (ask) raysQuery.end();
    } else {
      drawTriangle();
    }
    if (!whole) gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (kind === 'geometry' && y1 === height) {
      geometryKey = frame.geometry;
      stats.geometryPasses += 1;
    }
    if ((kind === 'shade' || kind === 'single') && y1 === height) stats.shadingPasses += 1;
    if (kind === 'rays' && y1 === height) stats.raysPasses += 1;
  }

  /** What a frame is, said in stats as soon as it starts (a sliced frame shows later). */
  function frameStats(frame) {
    const { plan, width, height } = frame;
    const key = plan.path === 'split' ? plan.rays.key : plan.single.key;
    Object.assign(stats, {
      programKey: currentDefines().key, compileMs: plan.entries.reduce((sum, entry) => sum + (entry.compileMs ?? 0), 0), width, height,
      quality: scene.quality.name, cameraModel: scene.cameraModel, path: plan.path, pathReason: plan.reason, antialias: key.endsWith('+aa'),
    });
  }

  /** A frame is on the canvas. */
  function shownStats(slicesShown) {
    Object.assign(stats, { frames: stats.frames + 1, gpuMs: timer.lastMs, slices: slicesShown });
  }

  /** A whole frame now, straight to the canvas. */
  function render() {
    if (disposed) throw new Error('createBlackHole: render() after dispose()');
    if (gl.isContextLost()) return false;
    const started = now();
    const plan = readyPlan();
    if (!plan) return false;
    abandonPending();
    const frame = prepareFrame(plan);
    timer.poll();
    const query = timer.begin();
    for (const [kind, entry] of framePasses(frame)) drawPass(frame, kind, entry, 0, frame.height, null);
    timer.end(query);
    // A one-off frame is timed to completion: reading one pixel waits for the
    // GPU (gl.finish() need not). The loop times frame intervals instead.
    if (!loop) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, syncPixel);
    shownStats(1);
    if (!loop) stats.frameMs = now() - started;
    return true;
  }

  /** A sliced frame stopped half-way leaves the geometry targets half-written. */
  function abandonPending() {
    if (pending?.wroteGeometry) geometryKey = null;
    pending = null;
  }

  /**
   * At most `budgetMs` (the frameBudget option unless given) of GPU work
   * towards the next frame. A frame whose learnt cost fits is drawn whole;
   * one that does not is drawn in bands of rows into an offscreen target,
   * one band per call, and shown (copied to the canvas) when its last band is
   * done; a frame under way keeps the options it started with. Returns
   * { presented, pending }: whether a new frame is on the canvas now, and
   * whether there is more to draw (a frame under way, or options newer than
   * the frame just shown).
   */
  function advance(budgetMs = opts.frameBudget) {
    if (disposed) throw new Error('createBlackHole: advance() after dispose()');
    if (budgetMs === null || budgetMs === undefined) return { presented: render(), pending: false };
    if (gl.isContextLost()) return { presented: false, pending: false };
    if (slices.busy()) return { presented: false, pending: true };
    // A frame under way finishes with the options it started with (so that a drag still shows
    // frames on a slow GPU), unless the canvas changed size or one of its programs was evicted.
    if (pending && (pending.width !== canvas.width || pending.height !== canvas.height
      || !pending.frame.plan.entries.every((entry) => gl.isProgram(entry.program)))) abandonPending();
    if (!pending) {
      const plan = readyPlan();
      if (!plan) return { presented: false, pending: true };
      const frame = prepareFrame(plan);
      const passes = framePasses(frame);
      const pixels = frame.width * frame.height;
      const costs = passes.map(([kind]) => slices.cost(kind, pixels));
      if (costs.every((c) => c !== undefined) && costs.reduce((a, b) => a + b, 0) <= budgetMs) {
        for (const [kind, entry] of passes) drawPass(frame, kind, entry, 0, frame.height, null);
        slices.submitted(passes.map(([kind]) => [kind, pixels]));
        shownStats(1);
        stats.frameMs = costs.reduce((a, b) => a + b, 0); // the learnt cost: this frame has not been waited for
        return { presented: true, pending: false };
      }
      pending = { frame, passes, index: 0, y: 0, lastRows: 0, count: 0, width: frame.width, height: frame.height, wroteGeometry: false, started: now(), version };
    }
    const p = pending;
    const [kind, entry] = p.passes[p.index];
    const { width, height } = p.frame;
    const rows = slices.rows(kind, width, budgetMs, height - p.y, p.lastRows);
    const target = frameTarget.ensure(width, height);
    drawPass(p.frame, kind, entry, p.y, p.y + rows, target);
    if (kind === 'geometry') p.wroteGeometry = true;
    slices.submitted([[kind, rows * width]]);
    p.count += 1;
    p.y += rows;
    p.lastRows = rows;
    if (p.y < height) return { presented: false, pending: true };
    p.index += 1;
    p.y = 0;
    p.lastRows = 0;
    if (p.index < p.passes.length) return { presented: false, pending: true };
    // The last band is in: show the frame.
    frameTarget.show();
    pending = null;
    shownStats(p.count);
    stats.frameMs = now() - p.started; // from its first slice to the canvas
    // Options changed while it was drawn: the caller has a newer frame to draw.
    return { presented: true, pending: p.version !== version };
  }

  function encode(type, quality) {
    if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type, quality });
    return new Promise((resolve, reject) => {
      canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(`createBlackHole: the canvas could not encode "${type}"`))), type, quality);
    });
  }

  /** Draws the current options with antialiasing, hands the canvas to `read`, and puts the options back. */
  async function refined(read) {
    const before = opts.antialias;
    renderer.set({ antialias: true });
    try {
      await renderer.ready;
      if (!render()) throw new Error('createBlackHole: could not draw the refined frame (the WebGL context is lost)');
      return await read();
    } finally {
      renderer.set({ antialias: before });
    }
  }

  const renderer = {
    get ready() {
      if (disposed) return Promise.reject(new Error('createBlackHole: disposed'));
      return program().ready;
    },
    get options() {
      return opts;
    },
    stats,
    gl,
    set(partial) {
      const resolved = resolveScene(partial, opts); // throws before anything changes
      scene = resolved;
      opts = resolved.options;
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
    /**
     * The canvas's pixels, top row first. With { antialias: true }: a
     * promise of the refined frame (extra rays at edges, see the antialias
     * option) drawn now for the current options, which stay as they were.
     */
    readPixels(request) {
      if (request?.antialias) return refined(() => renderer.readPixels());
      const { width, height } = canvas;
      const data = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
      const row = width * 4;
      const flipped = new Uint8Array(data.length); // GL rows run bottom to top
      for (let y = 0; y < height; y++) flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
      return { width, height, data: flipped };
    },
    /**
     * The current options drawn now and encoded by the canvas (PNG unless
     * `type` names another format the browser supports), at the canvas's
     * full size; { antialias: true } as the third argument asks for the
     * refined frame. Waits for the program; rejects if it fails or the canvas
     * cannot encode.
     */
    async toBlob(type = 'image/png', quality, request) {
      if (request?.antialias) return refined(() => encode(type, quality));
      await renderer.ready;
      if (!render()) throw new Error('createBlackHole: toBlob() could not draw a frame (the WebGL context is lost)');
      return encode(type, quality);
    },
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
      cache.clear();
      timer.dispose();
      diskNoise.dispose();
      galaxyDust.dispose();
      geometryTargets.dispose();
      slices.dispose();
      raysQuery.dispose();
      frameTarget.dispose();
      gl.deleteBuffer(bufferInfo.attribs.position.buffer);
      gl.deleteVertexArray(vertexArray);
      gl.deleteVertexArray(pointsArray);
      current = null;
    },
  };
  program(); // start compiling the first program now
  return renderer;
}
