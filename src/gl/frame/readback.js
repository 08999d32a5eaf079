// What a caller reads back of a drawn frame: the canvas's pixels, top row
// first, and the canvas encoded as an image.

/** { width, height, data } of the canvas's drawing buffer, rows from the top (GL's run from the bottom). */
export function readCanvasPixels(gl, canvas) {
  const { width, height } = canvas;
  const data = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  const row = width * 4;
  const flipped = new Uint8Array(data.length);
  for (let y = 0; y < height; y++) flipped.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
  return { width, height, data: flipped };
}

/** The canvas as an image of `type` (an OffscreenCanvas's convertToBlob, else toBlob). */
export function encodeCanvas(canvas, type, quality) {
  if (typeof canvas.convertToBlob === 'function') return canvas.convertToBlob({ type, quality });
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(`createBlackHole: the canvas could not encode "${type}"`))), type, quality);
  });
}
