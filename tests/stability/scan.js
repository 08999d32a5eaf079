// Whole-image scans for the stability suite: broken pixels (the shader marks a
// NaN or infinite ray white in the fate view, magenta in colour), isolated
// speckles, and finiteness of everything traceRay returns.

const key = (data, i) => (data[i] << 24) | (data[i + 1] << 16) | (data[i + 2] << 8) | data[i + 3];

/** Pixels (off the border) that differ from all 8 neighbours: `differs(value(x, y), value(nx, ny))`. */
function speckles(image, value, differs) {
  const { width, height } = image;
  const found = [];
  for (let y = 1; y < height - 1; y++) {
    for (let x = 1; x < width - 1; x++) {
      const here = value(x, y);
      let alone = true;
      for (let dy = -1; dy <= 1 && alone; dy++) {
        for (let dx = -1; dx <= 1 && alone; dx++) if ((dx || dy) && !differs(here, value(x + dx, y + dy))) alone = false;
      }
      if (alone) found.push([x, y]);
    }
  }
  return found;
}

/** Fate image: counts by class, broken (white) pixels, and pixels of a class none of their neighbours has. */
export function scanFate(image) {
  const { data, width } = image;
  const at = (x, y) => key(data, (y * width + x) * 4);
  let broken = 0;
  const counts = { horizon: 0, escaped: 0, undecided: 0, disk: 0 };
  for (let i = 0; i < data.length; i += 4) {
    if (data[i] === 255 && data[i + 1] === 255 && data[i + 2] === 255) broken++;
    else {
      if (data[i] === 255) counts.undecided++;
      else if (data[i + 2] === 255) counts.escaped++;
      else counts.horizon++;
      if (data[i + 1] === 255) counts.disk++;
    }
  }
  const isolated = speckles(image, at, (a, b) => a !== b);
  return { broken, counts, speckles: isolated };
}

/** Colour image: magenta (broken) pixels, alpha other than 255, and luminance outliers against all 8 neighbours. */
export function scanColor(image, { contrast = 96 } = {}) {
  const { data, width } = image;
  let broken = 0;
  let badAlpha = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i] === 255 && data[i + 1] === 0 && data[i + 2] === 255) broken++;
    if (data[i + 3] !== 255) badAlpha++;
  }
  const lum = (x, y) => {
    const i = (y * width + x) * 4;
    return 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
  };
  // A speckle stands out from every neighbour by more than `contrast`, up or down.
  const isolated = speckles(image, lum, (a, b) => Math.abs(a - b) > contrast);
  return { broken, badAlpha, speckles: isolated };
}

/** True when every number anywhere in `value` (arrays, objects) is finite. */
export function allFinite(value) {
  if (typeof value === 'number') return Number.isFinite(value);
  if (Array.isArray(value)) return value.every(allFinite);
  if (value && typeof value === 'object') return Object.values(value).every(allFinite);
  return true;
}
