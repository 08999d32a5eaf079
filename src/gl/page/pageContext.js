// One WebGL2 context for every <black-hole-view> of a page, as <model-viewer>
// shares one among its elements: a browser keeps about 16 live contexts a
// page and drops the oldest, and each context compiles its own programs. The
// context draws on a canvas outside the document; each view keeps its picture
// in a framebuffer of its own and shows it on its own canvas (viewSurface.js):
// where the browser can, the context is an OffscreenCanvas's and the picture
// is handed over as an ImageBitmap (transferToImageBitmap: the buffer moves,
// no copy), else blitted to a canvas and copied by the view's 2D context.
// The hand-over costs 0.30–0.58 of the 2D copy (npm run bench:copy).
// Programs are compiled and textures baked once for the page, in one cache,
// one band of work is in flight at a time (frame/slices.js), and what the
// views hold is kept within the page's memory budget (pageBudget.js).
// A lost context is every view's: each view's canvas is told (the same
// 'webglcontextlost' / 'webglcontextrestored' events a canvas of its own
// would get), after the page has made its cache again.

import { CONTEXT_ATTRIBUTES, WebGLUnavailableError } from '../surface/contextAttributes.js';
import { createProgramCache } from '../program/program.js';
import { createFlight } from '../frame/slices.js';
import { createBakedTextures } from '../textures/bakedTextures.js';
import { pageBudget } from './pageBudget.js';

/**
 * Programs the page keeps compiled: a split frame has four (a turned camera
 * three more), and an article's or a gallery's views use a few dozen.
 */
export const PAGE_PROGRAM_CACHE_SIZE = 64;

let page = null;

// Each picture is handed over or copied out in the task that drew it: nothing need be kept.
const ATTRIBUTES = { ...CONTEXT_ATTRIBUTES, preserveDrawingBuffer: false };

/** { canvas, gl, viewContext ('bitmaprenderer' | '2d') }: an OffscreenCanvas's context if the browser has one and views can take its bitmaps. */
function makeContext() {
  const bitmaps = typeof OffscreenCanvas === 'function' && document.createElement('canvas').getContext('bitmaprenderer');
  if (bitmaps) {
    const canvas = new OffscreenCanvas(1, 1);
    const gl = canvas.getContext('webgl2', ATTRIBUTES);
    if (gl && typeof canvas.transferToImageBitmap === 'function') return { canvas, gl, viewContext: 'bitmaprenderer' };
  }
  const canvas = Object.assign(document.createElement('canvas'), { width: 1, height: 1 });
  return { canvas, gl: canvas.getContext('webgl2', ATTRIBUTES), viewContext: '2d' };
}

/** The page's context, made the first time a view asks for it. */
export function pageContext() {
  if (page) return page;
  const { canvas, gl, viewContext } = makeContext();
  if (!gl) throw new WebGLUnavailableError();
  const views = new Set(); // the canvases of the views drawing with it
  let cache = createProgramCache(gl, PAGE_PROGRAM_CACHE_SIZE);
  let parallel = gl.getExtension('KHR_parallel_shader_compile');
  let flight = createFlight(gl); // one band in flight for every view (frame/slices.js)
  let textures = createBakedTextures(gl);
  const budget = pageBudget(() => textures.bytes);
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // asks the browser to restore it
    for (const view of views) view.dispatchEvent(new Event('webglcontextlost', { cancelable: true }));
  });
  canvas.addEventListener('webglcontextrestored', () => {
    cache = createProgramCache(gl, PAGE_PROGRAM_CACHE_SIZE); // the old programs went with the context
    parallel = gl.getExtension('KHR_parallel_shader_compile');
    flight = createFlight(gl);
    textures = createBakedTextures(gl);
    for (const view of [...views]) view.dispatchEvent(new Event('webglcontextrestored'));
  });
  page = {
    canvas,
    gl,
    /** The context a view's canvas shows its frames with. */
    viewContext,
    get cache() {
      return cache;
    },
    get parallel() {
      return parallel;
    },
    get flight() {
      return flight;
    },
    get textures() {
      return textures;
    },
    budget,
    join(viewCanvas) {
      views.add(viewCanvas);
    },
    leave(viewCanvas) {
      views.delete(viewCanvas);
      // The last view gone: the drawing buffer shrinks back (a large view's copy area is not kept).
      if (views.size === 0) Object.assign(canvas, { width: 1, height: 1 });
    },
    /**
     * Shows the picture in `framebuffer` (`width` × `height`) on a view's
     * canvas through `context` (its viewContext): blitted to the drawing
     * buffer (the view's size, for a bitmap; else grown to the largest
     * view, its bottom rows), then handed over or copied out.
     */
    show(framebuffer, width, height, context) {
      if (viewContext === 'bitmaprenderer') {
        if (canvas.width !== width || canvas.height !== height) Object.assign(canvas, { width, height });
      } else {
        if (canvas.width < width) canvas.width = width;
        if (canvas.height < height) canvas.height = height;
      }
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, framebuffer);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
      gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      if (viewContext === 'bitmaprenderer') {
        context.transferFromImageBitmap(canvas.transferToImageBitmap());
      } else {
        context.globalCompositeOperation = 'copy';
        context.drawImage(canvas, 0, canvas.height - height, width, height, 0, 0, width, height);
      }
    },
  };
  return page;
}
