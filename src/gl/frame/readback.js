// What a caller reads back of a drawn frame: pixels top row first, and the
// canvas encoded as an image.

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
