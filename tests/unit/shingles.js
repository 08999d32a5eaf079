// Runs of words ("shingles") of a text, normalised (lower case, letters and
// digits only) and hashed with 32-bit FNV-1a, for the article's
// own-words test (tests/unit/article-words.test.js).

/** A run this long shared with the seed fails the test: "no run of more than seven words". */
export const SHINGLE_WORDS = 8;

export const words = (text) => text.toLowerCase().replace(/[’']/g, '').split(/[^a-z0-9]+/).filter(Boolean);

function fnv1a(text) {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, '0');
}

/** Map hash → the run itself, for every run of SHINGLE_WORDS words of `text`. */
export function shingles(text) {
  const w = words(text);
  const out = new Map();
  for (let i = 0; i + SHINGLE_WORDS <= w.length; i++) {
    const run = w.slice(i, i + SHINGLE_WORDS).join(' ');
    out.set(fnv1a(run), run);
  }
  return out;
}

export const shingleHashes = (text) => new Set(shingles(text).keys());
