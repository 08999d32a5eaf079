// <black-hole-view>'s controls: the gesture listeners its `controls` policy
// asks for (gestures.js), its accessible label, which says how to use them,
// the hint a wheel or one finger gets, and a step of the reader's orbit. Methods of the element (mixed into
// its prototype by element.js), so that `this` is the view.

import { clampOrbit, nearestDistance } from '../../physics/orbit.js';
import { parseControls } from './attributes.js';
import { isMac, listenForGestures } from './gestures.js';

const HINT_MS = 1500;
/** The drawing buffer's scale while the reader moves the camera, and how long after the last step it refines. */
export const MOTION_SCALE = 0.5;
const REFINE_AFTER_MS = 180;

export const CONTROLS_METHODS = {
  /** A step of the reader's orbit: { azimuth, inclination } in degrees, zoom as a factor on the distance. */
  moveCamera(change) {
    if (!this.renderer || !this.view || this.dataset.state === 'error') return;
    if (this.clock) this.pause(); // the reader takes over
    const v = this.view;
    this.view = clampOrbit({
      distance: v.distance * (change.zoom ?? 1),
      inclination: v.inclination + (change.inclination ?? 0),
      azimuth: v.azimuth + (change.azimuth ?? 0),
    }, nearestDistance(this.getAttribute('motion') ?? 'static'));
    // A step about the axis alone, on a renderer that keeps its marched rays across such a turn
    // (the split frame), redraws from them at full size: a smaller buffer would march them all again.
    // Any other step draws at MOTION_SCALE until the reader stops.
    const turnOnly = !change.inclination && (change.zoom ?? 1) === 1 && this.renderer.stats.path === 'split';
    if (!turnOnly && !this.reduced) {
      this.renderer.set({ pixelRatio: this.basePixelRatio * MOTION_SCALE });
      this.reduced = true;
    }
    this.moving = true;
    clearTimeout(this.refine);
    this.refine = setTimeout(() => {
      this.moving = false;
      if (this.reduced) this.renderer?.set({ pixelRatio: this.basePixelRatio });
      this.reduced = false;
      this.updateReadout();
      this.schedule();
    }, REFINE_AFTER_MS);
    this.renderer.set({ camera: this.cameraFor(this.view) });
    this.announceCamera('user-interaction');
    this.schedule();
  },

  setLabel() {
    const controls = this.controlsPolicy;
    const how = controls === 'none' ? ''
      : `; drag${controls === 'cooperative' ? ' sideways' : ''} to orbit, ${controls === 'cooperative' ? `${isMac() ? '⌘' : 'Ctrl'} + scroll` : 'scroll'} or pinch to zoom, arrow keys when focused`;
    const label = this.getAttribute('alt') ?? this.getAttribute('aria-label') ?? `A black hole rendered live${how}`;
    this.viewBox.setAttribute('aria-label', label);
  },

  showHint(text) {
    this.hintBox.textContent = text;
    this.hintBox.classList.add('shown');
    clearTimeout(this.hintTimer);
    this.hintTimer = setTimeout(() => this.hintBox.classList.remove('shown'), HINT_MS);
  },

  /** (Re)attaches the gesture listeners the `controls` policy asks for; 'none' attaches none. */
  setControls() {
    this.controlsAbort?.abort();
    this.pointers.clear();
    let policy;
    try {
      policy = parseControls(this.getAttribute('controls'));
    } catch (error) {
      this.fail(error);
      policy = 'none';
    }
    this.controlsPolicy = policy;
    this.viewBox.dataset.controls = policy;
    if (policy === 'none') {
      this.viewBox.removeAttribute('tabindex');
      return;
    }
    this.viewBox.tabIndex = 0;
    this.controlsAbort = new AbortController();
    listenForGestures(this.viewBox, policy, this.controlsAbort.signal, {
      pointers: this.pointers,
      move: (change) => this.moveCamera(change),
      hint: (text) => this.showHint(text),
    });
  },
};
