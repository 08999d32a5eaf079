// Where a renderer's frames go when it has a canvas of its own
// (createBlackHole(canvas, …)): its own context, drawn straight into the
// canvas's drawing buffer, and its own program cache.
//
// A surface is { gl, canvas, resources(), output(), present(), readPixels(),
// sync(), ownsPrograms, setBudget(), visible, pictureBytes(), bytes, dispose() };
// src/gl/surface/viewSurface.js is the other
// one, a view on the page's shared context. Lost and restored contexts arrive
// as the canvas's own 'webglcontextlost' / 'webglcontextrestored' events.

import { CONTEXT_ATTRIBUTES, WebGLUnavailableError } from './contextAttributes.js';
import { PROGRAM_CACHE_SIZE, createProgramCache } from '../program/program.js';
import { flipRows } from '../frame/readback.js';
import { createBakedTextures } from '../textures/bakedTextures.js';
import { DEFAULT_MEMORY_BUDGET, createMemoryBudget } from '../page/memoryBudget.js';

export function createCanvasSurface(canvas, options) {
  // preserveDrawingBuffer: readPixels() works at any time, and the last frame stays while a program compiles.
  const gl = canvas.getContext('webgl2', { ...CONTEXT_ATTRIBUTES, preserveDrawingBuffer: true });
  if (!gl) throw new WebGLUnavailableError();
  let cache = null;
  let textures = null;
  // Its own budget (the memoryBudget option), for its own targets and textures.
  const budget = createMemoryBudget(options.memoryBudget ?? DEFAULT_MEMORY_BUDGET, () => textures?.bytes ?? 0);
  const syncPixel = new Uint8Array(4);
  return {
    gl,
    canvas,
    /** The renderer's programs and textures are its own: dispose() deletes them. */
    ownsPrograms: true,
    /** { cache, parallel, textures, budget } made (again, after a lost context) on this context. */
    resources() {
      cache = createProgramCache(gl, PROGRAM_CACHE_SIZE);
      textures = createBakedTextures(gl);
      return { cache, parallel: gl.getExtension('KHR_parallel_shader_compile'), flight: null, textures, budget };
    },
    /** The memoryBudget option (null: the default). */
    setBudget(mib) {
      budget.mib = mib ?? DEFAULT_MEMORY_BUDGET;
    },
    /** Whether it is in sight is the caller's business: it always draws when asked. */
    visible: true,
    /** The picture is the canvas's drawing buffer. */
    pictureBytes: () => 0,
    /** The framebuffer a frame's picture is drawn into: the canvas's. */
    output: () => null,
    /** Nothing to copy: the picture is on the canvas. */
    present() {},
    /** { width, height, data } of the canvas, rows from the top. */
    readPixels() {
      const { width, height } = canvas;
      const data = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
      return { width, height, data: flipRows(data, width, height) };
    },
    /** Waits for the GPU: reading a pixel does (gl.finish() need not). */
    sync() {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, syncPixel);
    },
    /** Nothing beyond the canvas's own drawing buffer. */
    bytes: 0,
    dispose() {
      cache?.clear();
      textures?.dispose();
      cache = null;
      textures = null;
    },
  };
}
