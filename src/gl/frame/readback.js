// What a caller reads back of a drawn frame: pixels top row first, and the
// canvas encoded as an image; either of the refined frame on request.

/** `data`'s rows (`width` × `height` RGBA, GL's order, from the bottom) from the top. */
export function flipRows(data, width, height) {
  const row = width * 4;
  const flipped = new Uint8Array(data.length);
  for (let y = 0; y < height; y++) flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return flipped;
}

/** The canvas as an image of `type` (an OffscreenCanvas's convertToBlob, else toBlob). */
export function encodeCanvas(canvas, type, quality) {
  if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type, quality });
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(`createBlackHole: the canvas could not encode "${type}"`))), type, quality);
  });
}

/**
 * The renderer's readPixels() and toBlob(), for `renderer()` (its set(),
 * ready and options), `render()` (a whole frame now) and its surface.
 */
export function readbackMethods(renderer, render, surface) {
  /** Draws the current options with antialiasing, hands the canvas to `read`, and puts the options back. */
  async function refined(read) {
    const before = renderer().options.antialias;
    renderer().set({ antialias: true });
    try {
      await renderer().ready;
      if (!render()) throw new Error('createBlackHole: could not draw the refined frame (the WebGL context is lost)');
      return await read();
    } finally {
      renderer().set({ antialias: before });
    }
  }
  return {
    /**
     * The canvas's pixels, top row first. With { antialias: true }: a
     * promise of the refined frame (extra rays at edges, see the antialias
     * option) drawn now for the current options, which stay as they were.
     */
    readPixels(request) {
      if (request?.antialias) return refined(() => surface.readPixels());
      return surface.readPixels();
    },
    /**
     * The current options drawn now and encoded by the canvas (PNG unless
     * `type` names another format the browser supports), at the canvas's
     * full size; { antialias: true } as the third argument asks for the
     * refined frame. Waits for the program; rejects if it fails or the canvas
     * cannot encode.
     */
    async toBlob(type = 'image/png', quality, request) {
      if (request?.antialias) return refined(() => encodeCanvas(surface.canvas, type, quality));
      await renderer().ready;
      if (!render()) throw new Error('createBlackHole: toBlob() could not draw a frame (the WebGL context is lost)');
      return encodeCanvas(surface.canvas, type, quality);
    },
  };
}
