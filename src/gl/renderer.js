// createBlackHole(canvas, options): the embeddable renderer. One full-screen
// pass of shaders/main.frag, specialised by a define header per scene, with
// compiled programs cached by that header. Uniform changes redraw; define
// changes recompile (or hit the cache).

import { createBufferInfoFromArrays, createProgramInfoFromProgram, setUniforms } from 'twgl.js';
import { sceneDefines } from './defines.js';
import { resolveScene } from '../physics/scene.js';
import { PROGRAM_CACHE_SIZE, createProgramCache, startProgram } from './program.js';
import { fragmentSource, vertexSource } from './shaderSource.js';
import { shearClocks } from './shear.js';
import { createGpuTimer } from './gpuTimer.js';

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
  let timer;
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
  // frameMs: a one-off render() to completion, or the loop's smoothed frame interval;
  // gpuMs: the GPU's own time for a recent frame where a timer query exists, else null.
  const stats = { frameMs: 0, gpuMs: null, compileMs: 0, programKey: '', quality: '', cameraModel: '', width: 0, height: 0, frames: 0, contextLost: false };
  // The cache entry the options ask for, looked up (and compiled) only when a
  // frame or `ready` needs it: a burst of set() calls costs no compiles.
  let current = null;
  const program = () => (current ??= entryFor());
  let loop = null;
  let disposed = false;

  const currentDefines = () => sceneDefines(scene);

  function entryFor() {
    const defines = currentDefines();
    const cached = cache.get(defines.header);
    if (cached) return cached;
    const started = now();
    const entry = { key: defines.key, header: defines.header, program: null, programInfo: null, error: null };
    const handle = startProgram(gl, vertexSource(), fragmentSource(defines.header), parallel);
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

  function render() {
    if (disposed) throw new Error('createBlackHole: render() after dispose()');
    if (gl.isContextLost()) return false;
    const started = now();
    const entry = program();
    if (!entry.poll()) return false; // still compiling: the previous frame stays on screen
    if (entry.error) throw entry.error;
    resize();
    const { width, height } = canvas;
    gl.viewport(0, 0, width, height);
    gl.useProgram(entry.program);
    setUniforms(entry.programInfo, uniforms(width, height));
    gl.bindVertexArray(vertexArray);
    timer.poll();
    const query = timer.begin();
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    timer.end(query);
    gl.bindVertexArray(null);
    // A one-off frame is timed to completion: reading one pixel waits for the
    // GPU (gl.finish() need not). The loop times frame intervals instead.
    if (!loop) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, syncPixel);
    Object.assign(stats, { programKey: entry.key, compileMs: entry.compileMs, width, height, frames: stats.frames + 1, gpuMs: timer.lastMs, quality: scene.quality.name, cameraModel: scene.cameraModel });
    if (!loop) stats.frameMs = now() - started;
    return true;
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
      return renderer;
    },
    render,
    /** The short key of the program the current options ask for ('default/static/color/lensing+disk+…'). */
    get programKey() {
      return currentDefines().key;
    },
    /** The complete sources of the program the current options ask for (define header included). */
    get source() {
      const { header } = currentDefines();
      return { vertex: vertexSource(), fragment: fragmentSource(header) };
    },
    readPixels() {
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
     * full size. Waits for the program; rejects if it fails or the canvas
     * cannot encode.
     */
    async toBlob(type = 'image/png', quality) {
      await renderer.ready;
      if (!render()) throw new Error('createBlackHole: toBlob() could not draw a frame (the WebGL context is lost)');
      if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type, quality });
      return new Promise((resolve, reject) => {
        canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(`createBlackHole: the canvas could not encode "${type}"`))), type, quality);
      });
    },
    start() {
      if (loop || disposed) return renderer;
      let last = now();
      const tick = () => {
        if (!loop) return;
        render();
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
      gl.deleteBuffer(bufferInfo.attribs.position.buffer);
      gl.deleteVertexArray(vertexArray);
      current = null;
    },
  };
  program(); // start compiling the first program now
  return renderer;
}
