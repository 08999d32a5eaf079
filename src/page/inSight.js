// Whether an element is on screen, or near it, as a promise to wait on: the
// page mounts each figure a screen before it shows, and its live work (the
// cost figure's timed frames) runs while the reader can see it and waits while
// they read elsewhere, as the views draw only while seen.

/**
 * { seen(): a promise that resolves at once while `element` is on screen (or
 * within `margin` of it, a CSS length), else when it comes back; disconnect() }.
 */
export function watchSight(element, margin = '0px') {
  let visible = false;
  let waiting = [];
  const observer = new IntersectionObserver(([entry]) => {
    visible = entry.isIntersecting;
    if (!visible) return;
    for (const resolve of waiting) resolve();
    waiting = [];
  }, { rootMargin: `${margin} 0px` });
  observer.observe(element);
  return {
    seen: () => (visible ? Promise.resolve() : new Promise((resolve) => waiting.push(resolve))),
    disconnect() {
      observer.disconnect();
      for (const resolve of waiting) resolve();
      waiting = [];
    },
  };
}
