// Where a <black-hole-view>'s frames go: the page's shared context
// (src/gl/page/pageContext.js), a picture framebuffer of the view's own, and
// after each frame that picture on the view's canvas (an ImageBitmap handed
// over, or a 2D copy). The same interface as canvasSurface.js; readPixels()
// reads the view's framebuffer, exactly what was drawn, never another view's.
// The page's programs, baked textures and memory budget are every view's.

import { pageContext } from '../page/pageContext.js';
import { createFrameTarget } from '../frame/targets.js';
import { flipRows } from '../frame/readback.js';
import { offerMemoryBudget } from '../page/pageBudget.js';

export function createViewSurface(canvas, options) {
  const page = pageContext();
  const { gl } = page;
  const context = canvas.getContext(page.viewContext);
  if (!context) throw new Error(`<black-hole-view>: its canvas gives no ${page.viewContext} context (another context was asked of it)`);
  page.join(canvas);
  offerMemoryBudget(options.memoryBudget);
  // In sight or not, for the budget: a view out of sight gives its targets back first.
  let visible = true;
  const observer = typeof IntersectionObserver === 'function' ? new IntersectionObserver((entries) => { visible = entries.at(-1).isIntersecting; }) : null;
  observer?.observe(canvas);
  let picture = createFrameTarget(gl);
  let size = null; // the picture's, once drawn
  const syncPixel = new Uint8Array(4);
  const read = (x, y, width, height, data) => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, picture.ensure(size.width, size.height));
    gl.readPixels(x, y, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  };
  return {
    gl,
    canvas,
    /** The programs are the page's, shared with its other views. */
    ownsPrograms: false,
    resources() {
      picture = createFrameTarget(gl); // after a lost context the old one is gone with it
      size = null;
      return { cache: page.cache, parallel: page.parallel, flight: page.flight, textures: page.textures, budget: page.budget };
    },
    /** The memoryBudget option: the page's budget if nothing set it before (pageBudget.js). */
    setBudget: offerMemoryBudget,
    get visible() {
      return visible;
    },
    /** What the picture holds at width × height. */
    pictureBytes: (width, height) => width * height * 4,
    output(width, height) {
      size = { width, height };
      return picture.ensure(width, height);
    },
    present(width, height) {
      page.show(picture.ensure(width, height), width, height, context);
    },
    readPixels() {
      if (!size) return { width: canvas.width, height: canvas.height, data: new Uint8Array(canvas.width * canvas.height * 4) };
      const { width, height } = size;
      const data = new Uint8Array(width * height * 4);
      read(0, 0, width, height, data);
      return { width, height, data: flipRows(data, width, height) };
    },
    sync() {
      if (size) read(0, 0, 1, 1, syncPixel);
    },
    /** GPU memory the picture holds (RGBA8). */
    get bytes() {
      return picture.bytes;
    },
    dispose() {
      observer?.disconnect();
      picture.dispose();
      page.leave(canvas);
    },
  };
}
