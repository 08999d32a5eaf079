// <black-hole-view>: the renderer as an HTML element, a guest in someone
// else's page. Sized by CSS. Gestures cooperate with the page (README,
// "Gestures"): a plain wheel and a vertical swipe scroll the page; Ctrl/⌘ +
// wheel or a pinch zooms; a drag (sideways, on touch) orbits; arrow keys and
// +/− when focused. Each attribute is also a property, and changing one
// changes that one thing: the reader's orbit survives. While the camera moves
// the view renders at half resolution and refines when it stops; off screen
// it stops rendering. Every view of a page draws with the page's one context
// (src/gl/page/) and takes its turn in the page's frame budget.

import { ORBIT_LIMITS, orbitOf, orbitPosition } from '../../physics/orbit.js';
import { ATTRIBUTE_TABLE, ORBIT_ATTRIBUTES, VIEW_ATTRIBUTES, defineAttributeProperties, parseAttributes } from './attributes.js';
import { createViewRenderer } from '../renderer.js';
import { cancelViewFrame, requestViewFrame } from '../page/pageScheduler.js';
import { READOUT_HTML, createReadout } from './readout.js';
import { createMotionClock, tickMotionClock } from './motionClock.js';
import { ELEMENT_STYLE, elementStyleSheet } from './elementStyle.js';
import { CONTROLS_METHODS, MOTION_SCALE } from './controls.js';
import { listenForContext } from './contextEvents.js';

const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
const propertyOf = Object.fromEntries(ATTRIBUTE_TABLE.map((a) => [a.attribute, a.property]));

export function defineBlackHoleView(name = 'black-hole-view') {
  if (typeof customElements === 'undefined' || customElements.get(name)) return;

  class BlackHoleView extends HTMLElement {
    static get observedAttributes() {
      return ATTRIBUTE_TABLE.map((a) => a.attribute);
    }

    constructor() {
      super();
      // delegatesFocus: focusing the element (or clicking it) focuses the view inside.
      const root = this.attachShadow({ mode: 'open', delegatesFocus: true });
      // The style as a constructed sheet, shared by every view of the page: a page's
      // Content-Security-Policy that refuses inline <style> does not refuse it.
      const sheet = elementStyleSheet();
      if (sheet) root.adoptedStyleSheets = [sheet];
      root.innerHTML = `${sheet ? '' : `<style>${ELEMENT_STYLE}</style>`}
        <div class="view" part="view" role="img"><canvas part="canvas"></canvas></div>
        <div class="hint" part="hint" aria-hidden="true"></div>
        <div class="message" part="message" role="alert"></div>
        ${READOUT_HTML}`;
      this.readoutPanel = createReadout(root); // not `readout`: that is the attribute's property
      this.viewBox = root.querySelector('.view');
      this.canvas = root.querySelector('canvas');
      this.hintBox = root.querySelector('.hint');
      this.messageBox = root.querySelector('.message');
      this.renderer = null;
      this.view = null;            // { distance, inclination, azimuth }: the reader's orbit
      this.pendingOrbit = new Set(); // orbit attributes changed while disconnected
      this.readyKeys = new Set();  // programs announced by a ready event
      this.pointers = new Map();
      this.moving = false;
      this.reduced = false; // drawing at MOTION_SCALE while the reader moves
      this.visible = true;
      this.frame = 0; // 1 while the view waits for its turn in the page's frame loop
      // What the page's frame loop sees of this view.
      this.turn = { step: () => this.drawTurn(), budget: () => this.renderer?.options.frameBudget ?? 0 };
    }

    connectedCallback() {
      // A property set before the element was defined is an own property that hides the accessor: pass it on.
      for (const { property } of ATTRIBUTE_TABLE) {
        if (Object.hasOwn(this, property)) {
          const value = this[property];
          delete this[property];
          this[property] = value;
        }
      }
      this.motionQuery = globalThis.matchMedia?.('(prefers-reduced-motion: reduce)') ?? null;
      this.onMotionPreference = () => {
        this.updateAnimated();
        this.schedule();
      };
      this.motionQuery?.addEventListener?.('change', this.onMotionPreference);
      this.internal = new AbortController();
      listenForContext(this, this.internal.signal);
      this.observer = typeof IntersectionObserver === 'function'
        ? new IntersectionObserver(([entry]) => { this.visible = entry.isIntersecting; this.schedule(); })
        : null;
      this.observer?.observe(this);
      this.resizeObserver = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.schedule()) : null;
      this.resizeObserver?.observe(this);
      this.setControls();
      this.setLabel();
      // Reconnected (moved in the page): the reader's orbit stays, except what changed meanwhile.
      this.configure(this.view ? this.pendingOrbit : null);
      this.pendingOrbit = new Set();
    }

    disconnectedCallback() {
      this.clock = null;
      cancelViewFrame(this.turn);
      this.frame = 0;
      clearTimeout(this.refine);
      clearTimeout(this.hintTimer);
      this.moving = false;
      this.reduced = false;
      this.observer?.disconnect();
      this.resizeObserver?.disconnect();
      this.controlsAbort?.abort();
      this.internal?.abort();
      this.motionQuery?.removeEventListener?.('change', this.onMotionPreference);
      this.renderer?.dispose();
      this.renderer = null;
      this.readyKeys.clear();
    }

    attributeChangedCallback(name, old, value) {
      if (old === value) return;
      if (!this.isConnected) {
        if (ORBIT_ATTRIBUTES.includes(name)) this.pendingOrbit.add(name);
        return;
      }
      if (name === 'controls') {
        this.setControls();
        this.setLabel();
      } else if (name === 'alt') {
        this.setLabel();
      } else if (name === 'readout') {
        this.updateReadout();
      } else if (name === 'time-scale') {
        this.configure(new Set()); // checks it; the clock reads it at each frame
      } else if (VIEW_ATTRIBUTES.includes(name)) {
        if (name === 'motion') this.pause(); // a new path starts from where the camera is
        this.configure(new Set([name]));
      }
    }

    /** 'ready' | 'compiling' | 'error' | undefined (not yet connected). */
    get state() {
      return this.dataset.state;
    }

    fail(error) {
      this.dataset.state = 'error';
      this.messageBox.textContent = error.message;
      this.dispatchEvent(new CustomEvent('black-hole-error', { detail: error }));
      this.dispatchEvent(new ErrorEvent('error', { error, message: error.message }));
    }

    /**
     * Applies the attributes. `changed`: the attributes that changed (only
     * those orbit coordinates are taken from the attributes; the rest of the
     * reader's orbit stays), or null to take the whole orbit from them.
     */
    configure(changed) {
      try {
        const { view, options, timeScale } = parseAttributes(this);
        this.timeScaleValue = timeScale;
        if (!this.view || changed === null) this.view = view;
        else for (const name of changed) if (ORBIT_ATTRIBUTES.includes(name)) this.view[propertyOf[name]] = view[propertyOf[name]];
        this.basePixelRatio = options.pixelRatio ?? (globalThis.devicePixelRatio || 1);
        const all = {
          ...options,
          camera: { ...options.camera, ...(this.clock?.camera ?? this.cameraFor(this.view)) },
          pixelRatio: this.basePixelRatio * (this.reduced ? MOTION_SCALE : 1),
        };
        if (!this.renderer) this.renderer = createViewRenderer(this.canvas, all);
        else this.renderer.set(all);
        this.timeFixed = options.time !== null;
        this.updateAnimated();
        if (changed && [...changed].some((name) => ORBIT_ATTRIBUTES.includes(name))) this.announceCamera('none');
        this.messageBox.textContent = '';
        this.dataset.state = 'compiling';
        const renderer = this.renderer;
        const key = renderer.programKey;
        renderer.ready.then(() => {
          if (this.renderer !== renderer || renderer.programKey !== key) return;
          this.dataset.state = 'ready';
          if (!this.readyKeys.has(key)) {
            this.readyKeys.add(key);
            const detail = { programKey: key };
            this.dispatchEvent(new CustomEvent('black-hole-ready', { detail }));
            this.dispatchEvent(new CustomEvent('load', { detail }));
          }
          this.schedule();
        }, (error) => {
          if (this.renderer === renderer && renderer.programKey === key) this.fail(error);
        });
      } catch (error) {
        this.fail(error);
      }
    }

    /** The disk turns unless the page fixed a time or the reader prefers reduced motion (followed live). */
    updateAnimated() {
      this.animated = !this.timeFixed && !this.motionQuery?.matches;
    }

    cameraFor(view) {
      const { min, max } = ORBIT_LIMITS.inclination; // on the axis "up" would be parallel to the view
      const motion = this.getAttribute('motion') ?? undefined;
      return { position: orbitPosition(view.distance, clamp(view.inclination, min, max), view.azimuth), target: [0, 0, 0], up: [0, 1, 0], motion, velocity: undefined };
    }

    /** Runs the camera along its motion's path from where it is now; a drag, a new motion or pause() stops it. */
    play() {
      const motion = this.getAttribute('motion') ?? 'static';
      if (motion === 'static' || !this.renderer || !this.view || this.dataset.state === 'error') return;
      this.clock = createMotionClock(motion, this.cameraFor(this.view).position);
      this.schedule();
    }

    pause() {
      if (!this.clock) return;
      this.clock = null;
      if (this.renderer && this.view) {
        // At rest on the path, the camera moves as its named motion says at that point.
        try {
          this.renderer.set({ camera: this.cameraFor(this.view) });
        } catch (error) {
          this.fail(error);
        }
        this.schedule();
      }
    }

    get playing() {
      return Boolean(this.clock);
    }

    /** One step of the clock (motionClock.js): the camera moves on along its path. */
    advanceClock(now) {
      const step = tickMotionClock(this.clock, now, this.timeScaleValue ?? 1);
      this.view = orbitOf(step.position);
      this.renderer.set({ camera: step.camera });
      this.announceCamera('motion');
      if (step.done) {
        this.clock = null; // the fall has reached its end ('fall' r = 0.05, 'drop' 1.05): stay there, still moving inwards
        this.dispatchEvent(new CustomEvent('motion-end', { detail: { distance: this.view.distance } }));
      }
    }

    /** Coalesce every reason to draw into one turn in the page's frame loop (page/pageScheduler.js). */
    schedule() {
      if (this.frame || !this.renderer) return;
      this.frame = 1;
      requestViewFrame(this.turn);
    }

    /** This view's turn: the clock moves on, at most its frame budget of GPU work; returns the work submitted, ms. */
    drawTurn() {
      this.frame = 0;
      if (this.clock && !this.visible) this.clock.last = null; // off screen the path waits, with no jump on return
      if (!this.renderer || !this.visible || this.dataset.state === 'error') return 0;
      let pending = false;
      let work = 0;
      try {
        if (this.clock) this.advanceClock(performance.now());
        // At most the frame budget of GPU work per turn; a frame that costs more is sliced.
        ({ pending, work = 0 } = this.renderer.advance());
      } catch (error) {
        this.fail(error);
        return 0;
      }
      this.updateReadout();
      if (this.animated || this.clock || pending) this.schedule();
      return work;
    }

    /** The current frame as an image (PNG unless `type` says otherwise), at full resolution; { antialias: true } refines its edges. */
    async toBlob(type = 'image/png', quality, request) {
      if (!this.renderer) throw new Error('<black-hole-view>: toBlob() needs the element to be in a document');
      if (this.moving) {
        clearTimeout(this.refine);
        this.moving = false;
        if (this.reduced) this.renderer.set({ pixelRatio: this.basePixelRatio });
        this.reduced = false;
      }
      return this.renderer.toBlob(type, quality, request);
    }

    /** The readout (readout.js), while the attribute asks for it. */
    updateReadout() {
      if (this.hasAttribute('readout') && this.renderer) this.readoutPanel.update(this.renderer, !this.moving);
    }

    announceCamera(source) {
      const detail = { ...this.view };
      if (source === 'user-interaction') this.dispatchEvent(new CustomEvent('black-hole-camera', { detail }));
      this.dispatchEvent(new CustomEvent('camera-change', { detail: { ...detail, source } }));
    }
  }

  defineAttributeProperties(BlackHoleView.prototype);
  Object.assign(BlackHoleView.prototype, CONTROLS_METHODS);
  customElements.define(name, BlackHoleView);
}
