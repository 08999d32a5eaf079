// Figure labels keep their size on screen. An SVG figure scales with its
// width, so on a phone its 12-unit labels would shrink to a few pixels; this
// sets --svg-text-scale on each figure's <svg> to viewBox width ÷ drawn width
// (never below 1), and the stylesheet multiplies the labels' size by it.

const scaleOf = (svg) => {
  const box = svg.viewBox?.baseVal;
  const width = svg.getBoundingClientRect().width;
  return box && box.width > 0 && width > 0 ? Math.max(1, box.width / width) : 1;
};

export function scaleSvgText(container) {
  for (const svg of container.querySelectorAll('svg.figure-svg')) svg.style.setProperty('--svg-text-scale', scaleOf(svg).toFixed(3));
}

/** Keeps every figure body's labels scaled as the page resizes. */
export function keepSvgTextReadable(containers) {
  if (typeof ResizeObserver !== 'function') return;
  const observer = new ResizeObserver((entries) => entries.forEach((entry) => scaleSvgText(entry.target)));
  for (const container of containers) observer.observe(container);
}
