// Small helpers the figures share for building SVG.

const NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes, appended to `parent` when given. */
export function svgEl(name, attributes = {}, parent = null) {
  const el = document.createElementNS(NS, name);
  for (const [key, value] of Object.entries(attributes)) el.setAttribute(key, String(value));
  if (parent) parent.append(el);
  return el;
}

/** A log-scale axis map: value → coordinate between `from` and `to` for [lo, hi]. */
export function logScale(lo, hi, from, to) {
  const a = Math.log10(lo);
  const b = Math.log10(hi);
  return (value) => from + ((Math.log10(value) - a) / (b - a)) * (to - from);
}

/** Points → an SVG path's d attribute; refuses non-finite numbers so no NaN reaches the page. */
export function pathData(points) {
  return points
    .map(([x, y], i) => {
      if (!Number.isFinite(x) || !Number.isFinite(y)) throw new RangeError(`pathData: non-finite point (${x}, ${y})`);
      return `${i ? 'L' : 'M'}${x.toFixed(2)},${y.toFixed(2)}`;
    })
    .join('');
}
