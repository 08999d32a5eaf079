// <black-hole-view>: the renderer as an HTML element. Sized by CSS; orbit by
// mouse drag or touch, zoom by wheel or pinch, arrow keys and +/− when
// focused. While the camera moves it renders at half resolution and refines
// when the motion stops. Off screen it stops rendering.

import { orbitPosition } from '../physics/camera.js';
import { parseAttributes, VIEW_ATTRIBUTES } from './attributes.js';
import { createBlackHole } from './renderer.js';
import { estimateSteps } from '../physics/estimate.js';

const STYLE = `
:host { display: block; position: relative; aspect-ratio: 16 / 9; background: #000; outline: none; touch-action: none; }
:host(:focus-visible) { box-shadow: 0 0 0 2px #8ab4ff; }
canvas { display: block; width: 100%; height: 100%; }
.message { position: absolute; inset: 0; display: none; align-items: center; justify-content: center; padding: 1em;
  color: #f3d9c4; font: 14px/1.4 system-ui, sans-serif; text-align: center; white-space: pre-wrap; }
:host([data-state="error"]) .message { display: flex; }
.readout { position: absolute; right: 0.5em; bottom: 0.5em; display: none; max-width: 16em; padding: 0.3em 0.6em;
  background: rgba(10, 10, 14, 0.8); color: #e9e4dc; border-radius: 4px; font: 12px/1.5 ui-monospace, monospace; }
:host([readout]) .readout { display: block; }
:host([data-state="compiling"])::after { content: 'compiling…'; position: absolute; left: 0.6em; top: 0.5em;
  padding: 0.1em 0.5em; border-radius: 3px; background: rgba(10, 10, 14, 0.75); color: #e9e4dc; font: 12px system-ui, sans-serif; }
.readout summary { cursor: pointer; }
.readout dl { display: grid; grid-template-columns: auto auto; gap: 0 0.8em; margin: 0.3em 0 0; }
.readout dd { margin: 0; text-align: right; }
`;
const MOTION_SCALE = 0.5;   // resolution while the camera moves
const REFINE_AFTER_MS = 180;
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));

export function defineBlackHoleView(name = 'black-hole-view') {
  if (typeof customElements === 'undefined' || customElements.get(name)) return;

  class BlackHoleView extends HTMLElement {
    static get observedAttributes() {
      return [...VIEW_ATTRIBUTES, 'readout'];
    }

    constructor() {
      super();
      const root = this.attachShadow({ mode: 'open' });
      root.innerHTML = `<style>${STYLE}</style><canvas part="canvas"></canvas><div class="message" role="alert"></div>
        <details class="readout" part="readout"><summary>renderer</summary><dl>
          <dt>preset</dt><dd data-field="quality"></dd><dt>steps per pixel</dt><dd data-field="steps"></dd>
          <dt>frame</dt><dd data-field="frame"></dd><dt>GPU time</dt><dd data-field="gpu"></dd></dl></details>`;
      this.readoutFields = Object.fromEntries([...root.querySelectorAll('[data-field]')].map((el) => [el.dataset.field, el]));
      this.canvas = root.querySelector('canvas');
      this.messageBox = root.querySelector('.message');
      this.renderer = null;
      this.view = null;
      this.pointers = new Map();
      this.moving = false;
      this.visible = true;
      this.frame = 0;
    }

    connectedCallback() {
      if (!this.hasAttribute('tabindex')) this.tabIndex = 0;
      this.setAttribute('role', 'img');
      if (!this.hasAttribute('aria-label')) this.setAttribute('aria-label', 'A black hole rendered live; drag to orbit, scroll to zoom');
      this.listen();
      this.observer = typeof IntersectionObserver === 'function'
        ? new IntersectionObserver(([entry]) => { this.visible = entry.isIntersecting; this.schedule(); })
        : null;
      this.observer?.observe(this);
      this.resizeObserver = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.schedule()) : null;
      this.resizeObserver?.observe(this);
      this.configure();
    }

    disconnectedCallback() {
      cancelAnimationFrame(this.frame);
      this.observer?.disconnect();
      this.resizeObserver?.disconnect();
      this.abort?.abort();
      this.renderer?.dispose();
      this.renderer = null;
    }

    attributeChangedCallback() {
      if (this.isConnected) this.configure();
    }

    fail(error) {
      this.dataset.state = 'error';
      this.messageBox.textContent = error.message;
      this.dispatchEvent(new CustomEvent('black-hole-error', { detail: error }));
    }

    configure() {
      try {
        const { view, options } = parseAttributes(this);
        this.view = view;
        const all = { ...options, camera: { ...options.camera, ...this.cameraFor(view) } };
        all.pixelRatio = options.pixelRatio ?? (globalThis.devicePixelRatio || 1);
        this.basePixelRatio = all.pixelRatio;
        if (!this.renderer) this.renderer = createBlackHole(this.canvas, all);
        else this.renderer.set(all);
        // A reader who asks for less motion gets a still disk unless a page sets its own time.
        const still = globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
        this.animated = !this.hasAttribute('time') && !still;
        this.dataset.state = 'compiling';
        const renderer = this.renderer;
        renderer.ready.then(() => {
          if (this.renderer !== renderer) return;
          this.dataset.state = 'ready';
          this.dispatchEvent(new CustomEvent('black-hole-ready'));
          this.schedule();
        }, (error) => this.fail(error));
      } catch (error) {
        this.fail(error);
      }
    }

    cameraFor(view) {
      const inclination = clamp(view.inclination, 0.5, 179.5); // on the axis "up" would be parallel to the view
      return { position: orbitPosition(view.distance, inclination, view.azimuth), target: [0, 0, 0], up: [0, 1, 0] };
    }

    /** Coalesce every reason to draw into one animation frame. */
    schedule() {
      if (this.frame || !this.renderer) return;
      this.frame = requestAnimationFrame(() => {
        this.frame = 0;
        if (!this.renderer || !this.visible || this.dataset.state === 'error') return;
        try {
          this.renderer.render();
        } catch (error) {
          this.fail(error);
          return;
        }
        this.updateReadout();
        if (this.animated) this.schedule();
      });
    }

    /** The readout: preset, steps per pixel (CPU twin, coarse grid, redone when the view settles), frame and GPU time. */
    updateReadout() {
      if (!this.hasAttribute('readout') || !this.renderer) return;
      const { stats, options } = this.renderer;
      const f = this.readoutFields;
      f.quality.textContent = stats.quality;
      f.frame.textContent = `${stats.frameMs.toFixed(1)} ms`;
      f.gpu.textContent = stats.gpuMs === null ? 'no timer query' : `${stats.gpuMs.toFixed(2)} ms`;
      const key = JSON.stringify([options.camera, options.quality, options.effects.disk]);
      if (key !== this.stepsKey && !this.moving) {
        this.stepsKey = key;
        const camera = { ...options.camera, model: stats.cameraModel };
        const { mean, max } = estimateSteps(camera, options.quality, options.effects.disk ? options.disk : null);
        f.steps.textContent = `${mean.toFixed(0)} mean, ${max} max`;
      }
    }

    moveCamera(change) {
      const v = this.view;
      v.azimuth = (v.azimuth + (change.azimuth ?? 0)) % 360;
      v.inclination = clamp(v.inclination + (change.inclination ?? 0), 0.5, 179.5);
      v.distance = clamp(v.distance * (change.zoom ?? 1), 1.05, 1e4);
      if (!this.moving) this.renderer.set({ pixelRatio: this.basePixelRatio * MOTION_SCALE });
      this.moving = true;
      clearTimeout(this.refine);
      this.refine = setTimeout(() => {
        this.moving = false;
        this.renderer?.set({ pixelRatio: this.basePixelRatio });
        this.schedule();
      }, REFINE_AFTER_MS);
      this.renderer.set({ camera: this.cameraFor(v) });
      this.dispatchEvent(new CustomEvent('black-hole-camera', { detail: { ...v } }));
      this.schedule();
    }

    listen() {
      this.abort = new AbortController();
      const opts = { signal: this.abort.signal };
      this.addEventListener('pointerdown', (e) => {
        this.setPointerCapture(e.pointerId);
        this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
      }, opts);
      const release = (e) => this.pointers.delete(e.pointerId);
      this.addEventListener('pointerup', release, opts);
      this.addEventListener('pointercancel', release, opts);
      this.addEventListener('pointermove', (e) => {
        const last = this.pointers.get(e.pointerId);
        if (!last || !this.renderer || !this.view) return;
        const next = { x: e.clientX, y: e.clientY };
        if (this.pointers.size === 1) {
          this.moveCamera({ azimuth: -(next.x - last.x) * 0.3, inclination: -(next.y - last.y) * 0.3 });
        } else if (this.pointers.size === 2) {
          const other = [...this.pointers.entries()].find(([id]) => id !== e.pointerId)[1];
          const before = Math.hypot(last.x - other.x, last.y - other.y);
          const after = Math.hypot(next.x - other.x, next.y - other.y);
          if (before > 0 && after > 0) this.moveCamera({ zoom: before / after });
        }
        this.pointers.set(e.pointerId, next);
      }, opts);
      // After a context loss the renderer rebuilds itself on 'webglcontextrestored';
      // the element then draws again (a task later, once the renderer's own listener has run).
      this.canvas.addEventListener('webglcontextrestored', () => {
        setTimeout(() => this.renderer?.ready.then(() => this.schedule(), (error) => this.fail(error)));
      }, opts);
      this.addEventListener('wheel', (e) => {
        if (!this.renderer || !this.view) return;
        e.preventDefault();
        this.moveCamera({ zoom: Math.exp(clamp(e.deltaY, -100, 100) * 0.002) });
      }, { ...opts, passive: false });
      this.addEventListener('keydown', (e) => {
        if (!this.renderer || !this.view) return;
        const step = e.shiftKey ? 1 : 5;
        const change = {
          ArrowLeft: { azimuth: step }, ArrowRight: { azimuth: -step },
          ArrowUp: { inclination: -step }, ArrowDown: { inclination: step },
          '+': { zoom: 1 / 1.1 }, '=': { zoom: 1 / 1.1 }, '-': { zoom: 1.1 },
        }[e.key];
        if (!change) return;
        e.preventDefault();
        this.moveCamera(change);
      }, opts);
    }
  }

  customElements.define(name, BlackHoleView);
}
