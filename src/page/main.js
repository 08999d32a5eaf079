// The article page: loading the renderer defines <black-hole-view>; the
// parameters table drives the controls and the URL; figures mount when
// scrolled into view and update from one state object. Math is typeset and
// shader excerpts are filled in once, at load.

import 'virtual:page-fonts.css';
import '../index.js';
import { fillExcerpts } from './excerpts.js';
import { typesetMath } from './math.js';
import * as accuracyFigure from '../../figures/accuracy.js';
import * as costFigure from '../../figures/cost.js';
import * as impactFigure from '../../figures/impactParameter.js';
import * as sideViewFigure from '../../figures/sideView.js';
import * as wavefrontsFigure from '../../figures/wavefronts.js';
import * as aberrationFigure from '../../figures/aberration.js';
import * as diskMapFigure from '../../figures/diskMap.js';
import * as flatCurvedFigure from '../../figures/flatCurved.js';
import * as sphereFigure from '../../figures/sphereGeodesics.js';
import * as shadowSizeFigure from '../../figures/shadowSize.js';
import * as lensedStarFigure from '../../figures/lensedStar.js';
import * as rayPlaneFigure from '../../figures/rayPlane.js';
import * as diskShiftsFigure from '../../figures/diskShifts.js';
import * as shadowMotionFigure from '../../figures/shadowMotion.js';
import * as horizonFigure from '../../figures/horizon.js';
import * as kerrShadowFigure from '../../figures/kerrShadow.js';
import * as kerrOrbitsFigure from '../../figures/kerrOrbits.js';
import { fillNumbers } from './numbers.js';
import { keepSvgTextReadable, scaleSvgText } from './svgText.js';
import { measurePresetCosts } from './measureCost.js';
import { watchSight } from './inSight.js';
import { WebGLUnavailableError } from '../gl/renderer.js';
import { PARAMETERS, control, readState, writeState } from './params.js';
import { takesSpin } from '../physics/scene.js';

const state = { ...readState(), costs: {} };
const mounted = [];

function setState(change) {
  Object.assign(state, change);
  writeState(state);
  const hero = document.getElementById('hero-view');
  // A preset that cannot draw a spin (takesSpin, the scene's rule) shows the hole at rest, and the spin slider says so by being off.
  // A spin going to 0 goes first, so that the hero never holds such a preset with a spin, not even between the two attributes.
  const spinnable = takesSpin(state.quality);
  const heroSpin = spinnable ? state.spin : 0;
  if (heroSpin === 0) hero.setAttribute('spin', 0);
  hero.setAttribute('quality', state.quality);
  hero.setAttribute('spin', heroSpin);
  const spin = document.querySelector('#controls input[name="spin"]');
  if (spin) spin.disabled = !spinnable;
  // The shift section's renderer compiles only the shifts that are on.
  const off = ['doppler', 'beaming', 'gravitationalRedshift'].filter((name) => !state[name]);
  document.getElementById('shift-view').setAttribute('effects', off.map((name) => `-${name}`).join(' '));
  for (const { figure } of mounted) figure.update(state);
  announceDrawn(mounted.map(({ element }) => element));
  fillNumbers(state);
  placeFallingCamera();
}

/** Figure 19's falling camera goes where the slider says (pausing its fall), once per new value. */
function placeFallingCamera() {
  const view = document.getElementById('horizon-view');
  if (view.getAttribute('distance') === String(state.fallRadius)) return;
  if (view.playing) view.pause();
  view.setAttribute('distance', state.fallRadius);
  const slider = document.querySelector('#horizon-controls input[name="fallRadius"]');
  if (slider && Number(slider.value) !== state.fallRadius) slider.value = String(state.fallRadius); // a button moved it
}

/**
 * Tells a figure's watchers (the golden tests, a page that screenshots it)
 * that it has drawn the current state in its own fonts: once the fonts its
 * text needs are loaded, `data-drawn` counts its draws and a `drawn` event
 * carries { draws, state }. Laying it out first makes the browser ask for
 * those fonts, so that `document.fonts.ready` waits for them.
 */
const drawCounts = new WeakMap();
function announceDrawn(elements) {
  if (elements.length === 0) return;
  const snapshot = JSON.parse(JSON.stringify(state)); // once for all: the state they drew
  const draws = elements.map((element) => {
    const count = (drawCounts.get(element) ?? 0) + 1;
    drawCounts.set(element, count);
    return count;
  });
  document.body.getBoundingClientRect(); // one layout for all of them, after every update
  document.fonts.ready.then(() => {
    elements.forEach((element, i) => {
      if (Number(element.dataset.drawn ?? 0) >= draws[i]) return;
      element.dataset.drawn = String(draws[i]);
      element.dispatchEvent(new CustomEvent('drawn', { detail: { draws: draws[i], state: snapshot } }));
    });
  });
}

/**
 * A figure that grew above the reader's place moves what they are reading down. Browsers with
 * scroll anchoring (overflow-anchor) keep the place themselves; elsewhere (Safari) it is kept
 * here, by scrolling as far as the figure grew.
 */
const ANCHORS_ITSELF = typeof CSS !== 'undefined' && CSS.supports?.('overflow-anchor', 'auto');
function keepingReadingPlace(element, change) {
  if (ANCHORS_ITSELF) return change(); // no layout read where the browser anchors itself
  const before = element.getBoundingClientRect();
  const result = change();
  const grown = element.getBoundingClientRect().height - before.height;
  if (before.top < 0 && grown !== 0) window.scrollBy(0, grown);
  return result;
}

/**
 * Mount `module` into `element` when it comes within a screen's height of the
 * view, so that a reader scrolling down finds it drawn; `then` runs when it is
 * first in view itself (the cost figure's measuring, which takes the GPU).
 */
function mountWhenVisible(element, module, then) {
  const whenNear = (margin, run) => {
    const sight = watchSight(element, margin);
    sight.seen().then(() => {
      sight.disconnect();
      run();
    });
  };
  let figure = null;
  const mount = () => {
    if (figure) return;
    const start = performance.now();
    figure = keepingReadingPlace(element, () => module.mount(element, state));
    performance.measure(`mount ${element.id}`, { start }); // what the note reports; nothing asserts on it
    mounted.push({ element, figure });
    scaleSvgText(element);
    announceDrawn([element]);
  };
  whenNear('100%', mount);
  if (then) whenNear('0px', () => { mount(); then(figure); });
}

const costSight = watchSight(document.getElementById('figure-cost')); // the plot, its caption and its button

async function measure(button) {
  button.disabled = true;
  button.textContent = 'measuring…';
  setState({ costs: {}, costError: null, costMeasuring: true });
  try {
    await measurePresetCosts({ whileSeen: costSight.seen, onResult: (quality, cost) => setState({ costs: { ...state.costs, [quality]: cost } }) });
    button.textContent = 'measure again';
  } catch (error) {
    // No WebGL2 (or a failed program): the figure says why instead of the page throwing.
    setState({ costError: error instanceof WebGLUnavailableError ? 'this browser offers no WebGL2' : error.message });
    button.textContent = 'try again';
  } finally {
    button.disabled = false;
    setState({ costMeasuring: false });
  }
}

typesetMath();
fillExcerpts();
for (const parameter of PARAMETERS) {
  if (!parameter.group) continue;
  document.getElementById(parameter.group).append(control(parameter, state[parameter.name], (value) => setState({ [parameter.name]: value })));
}
// The main renderer's camera comes from the URL and goes back into it as the reader orbits.
const hero = document.getElementById('hero-view');
hero.setAttribute('distance', state.distance);
hero.setAttribute('inclination', state.elevation);
hero.setAttribute('azimuth', state.azimuth);
hero.addEventListener('black-hole-camera', (event) => {
  const round = (x) => Number(x.toFixed(2));
  Object.assign(state, { distance: round(event.detail.distance), elevation: round(event.detail.inclination), azimuth: round(event.detail.azimuth) });
  writeState(state);
});
setState({});
keepSvgTextReadable(document.querySelectorAll('.figure-body'));

mountWhenVisible(document.getElementById('figure-sphere-plot'), sphereFigure);
mountWhenVisible(document.getElementById('figure-flat-curved-plot'), flatCurvedFigure);
mountWhenVisible(document.getElementById('figure-impact-plot'), impactFigure);
mountWhenVisible(document.getElementById('figure-side-plot'), sideViewFigure);
mountWhenVisible(document.getElementById('figure-wavefronts-plot'), wavefrontsFigure);
mountWhenVisible(document.getElementById('figure-aberration-plot'), aberrationFigure);
mountWhenVisible(document.getElementById('figure-shadow-size-plot'), shadowSizeFigure);
mountWhenVisible(document.getElementById('figure-ray-plane-plot'), rayPlaneFigure);
mountWhenVisible(document.getElementById('figure-disk-shifts-plot'), diskShiftsFigure);
mountWhenVisible(document.getElementById('figure-disk-map-plot'), diskMapFigure);
mountWhenVisible(document.getElementById('figure-shadow-motion-plot'), shadowMotionFigure);
mountWhenVisible(document.getElementById('figure-horizon-plot'), horizonFigure);
mountWhenVisible(document.getElementById('figure-kerr-orbits-plot'), kerrOrbitsFigure);
mountWhenVisible(document.getElementById('figure-kerr-shadow-plot'), kerrShadowFigure);
mountWhenVisible(document.getElementById('figure-accuracy-plot'), accuracyFigure);
mountWhenVisible(document.getElementById('figure-lensed-star-plot'), lensedStarFigure);
const button = document.getElementById('measure-cost');
button.addEventListener('click', () => measure(button));
mountWhenVisible(document.getElementById('figure-cost-plot'), costFigure, () => measure(button));

// The moving camera's view: each button sets the motion and its start, then plays it.
const MOTION_STARTS = { fall: { motion: 'fall', distance: 20, inclination: 84 }, drop: { motion: 'drop', distance: 20, inclination: 84 }, orbit: { motion: 'orbit', distance: 3, inclination: 85 } };
const motionView = document.getElementById('motion-view');
document.getElementById('motion-controls').addEventListener('click', (event) => {
  const choice = event.target.closest('button')?.dataset.motion;
  if (!choice) return;
  if (choice === 'pause') {
    motionView.pause();
    return;
  }
  const start = MOTION_STARTS[choice];
  motionView.setAttribute('motion', start.motion);
  motionView.distance = start.distance;
  motionView.inclination = start.inclination;
  motionView.azimuth = 0;
  motionView.play();
});

// Through the horizon: the slider puts the falling camera at its radius, the button plays the fall on from there,
// and the figure's marker follows the camera while it falls (without writing each step into the URL).
const horizonView = document.getElementById('horizon-view');
const horizonPlot = () => mounted.find(({ element }) => element.id === 'figure-horizon-plot')?.figure;
document.getElementById('horizon-play').addEventListener('click', () => horizonView.play());
const horizonControls = document.getElementById('horizon-controls');
for (const [radius, name] of horizonFigure.FALL_MOMENTS) {
  const moment = Object.assign(document.createElement('button'), { type: 'button', textContent: name });
  moment.dataset.radius = String(radius);
  horizonControls.insertBefore(moment, document.getElementById('horizon-play'));
}
horizonControls.addEventListener('click', (event) => {
  const radius = event.target.closest('button')?.dataset.radius;
  if (radius) setState({ fallRadius: Number(radius) });
});
horizonView.addEventListener('camera-change', (event) => {
  if (event.detail.source === 'motion') horizonPlot()?.update({ ...state, fallRadius: event.detail.distance });
});
horizonView.addEventListener('motion-end', (event) => setState({ fallRadius: Math.max(event.detail.distance, horizonFigure.HORIZON_RANGE.min) }));
