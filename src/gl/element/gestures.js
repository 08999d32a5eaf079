// <black-hole-view>'s gestures, by policy (README, "Gestures"). cooperative:
// a plain wheel is the page's (with a hint), Ctrl/⌘ + wheel or a trackpad
// pinch zooms, a touch orbits only once it clearly moves sideways (the view
// has touch-action: pan-y, so vertical swipes scroll the page), two fingers
// pinch; greedy: every gesture is the view's. Arrow keys and +/− when focused.
// `move` takes { azimuth, inclination } in degrees and `zoom` as a factor.

const WHEEL_ZOOM = 0.002;   // zoom factor per wheel pixel, as exp(WHEEL_ZOOM · deltaY)
const DRAG_DEGREES = 0.3;   // orbit degrees per pixel dragged
const LINE_PIXELS = 16;     // a wheel 'line' (deltaMode 1), in pixels
const TOUCH_SLOP = 8;       // px a touch must move sideways (more than up or down) before it orbits
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
export const isMac = () => /Mac|iPhone|iPad/.test(globalThis.navigator?.platform ?? '');

/** Listens on `view` until `signal` aborts; `pointers` is the element's map of active pointers. */
export function listenForGestures(view, policy, signal, { pointers, move, hint }) {
  const opts = { signal };
  view.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    view.setPointerCapture(e.pointerId);
    // A touch in cooperative mode orbits only once it clearly moves sideways: until then the
    // browser may still take it as a vertical pan of the page (and cancel it).
    const engaged = e.pointerType !== 'touch' || policy === 'greedy';
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY, engaged });
  }, opts);
  view.addEventListener('pointerup', (e) => pointers.delete(e.pointerId), opts);
  // The browser takes a vertical swipe for the page (touch-action: pan-y) and cancels the pointer.
  view.addEventListener('pointercancel', (e) => pointers.delete(e.pointerId), opts);
  view.addEventListener('pointermove', (e) => {
    const last = pointers.get(e.pointerId);
    if (!last) return;
    const next = { ...last, x: e.clientX, y: e.clientY };
    if (pointers.size === 1 && !last.engaged) {
      const dx = Math.abs(next.x - last.x0);
      if (!(dx > TOUCH_SLOP && dx > Math.abs(next.y - last.y0))) return;
      next.engaged = true; // from here on the drag is the view's
    } else if (pointers.size === 1) {
      move({ azimuth: -(next.x - last.x) * DRAG_DEGREES, inclination: -(next.y - last.y) * DRAG_DEGREES });
    } else if (pointers.size === 2) {
      const other = [...pointers.entries()].find(([id]) => id !== e.pointerId)[1];
      const before = Math.hypot(last.x - other.x, last.y - other.y);
      const after = Math.hypot(next.x - other.x, next.y - other.y);
      if (before > 0 && after > 0) move({ zoom: before / after });
    }
    pointers.set(e.pointerId, next);
  }, opts);
  // A trackpad pinch arrives as a wheel event with ctrlKey set.
  view.addEventListener('wheel', (e) => {
    if (policy === 'cooperative' && !e.ctrlKey && !e.metaKey) {
      hint(`${isMac() ? '⌘' : 'Ctrl'} + scroll to zoom`);
      return; // the page scrolls
    }
    e.preventDefault();
    const pixels = e.deltaY * (e.deltaMode === 1 ? LINE_PIXELS : e.deltaMode === 2 ? view.clientHeight : 1);
    move({ zoom: Math.exp(clamp(pixels, -100, 100) * WHEEL_ZOOM) });
  }, { ...opts, passive: false });
  view.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 1 : 5;
    const change = {
      ArrowLeft: { azimuth: step }, ArrowRight: { azimuth: -step },
      ArrowUp: { inclination: -step }, ArrowDown: { inclination: step },
      '+': { zoom: 1 / 1.1 }, '=': { zoom: 1 / 1.1 }, '-': { zoom: 1.1 },
    }[e.key];
    if (!change) return;
    e.preventDefault();
    move(change);
  }, opts);
}
