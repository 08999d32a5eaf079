// <black-hole-view>'s attributes, declared once: each one's property name,
// type, default and meaning. The element's properties, its option parsing,
// custom-elements.json and the README's table are all made from this table.
// Attribute strings become renderer options with errors that name the
// attribute and what it accepts.

import { DISK_DEFAULTS } from '../../physics/constants.js';
import { CAMERA_DEFAULTS, CAMERA_MODELS } from '../../physics/camera.js';
import { ORBIT_DEFAULTS } from '../../physics/orbit.js';
import { PRESET_NAMES } from '../../physics/presets.js';
import { CAMERA_MOTIONS } from '../../physics/motion.js';
import { DEFAULT_OPTIONS, EFFECT_DEFAULTS, EFFECT_NAMES, OUTPUTS, checkMemoryBudget } from '../../physics/scene.js';
import { DEFAULT_FRAME_BUDGET_MS } from '../frame/slices.js';
import { SKY_DEFAULTS, SKY_GALAXIES, SKY_ORIENTATIONS, SKY_STARS } from '../../physics/skyFrame.js';

/** How the element treats gestures: see README, "Gestures". */
export const CONTROLS = Object.freeze(['cooperative', 'greedy', 'none']);

const quoted = (names) => names.map((n) => `'${n}'`).join(' | ');

/**
 * type: how the property reads and writes ('number', 'string', 'boolean'
 * for presence); orbit: a camera coordinate, whose property follows the
 * reader's orbit; values: the allowed strings, for the manifest and types;
 * byProperty: what the property takes besides the attribute's strings (an
 * array, given by property only: it is held as it is, and the attribute removed).
 */
export const ATTRIBUTE_TABLE = Object.freeze([
  { attribute: 'distance', property: 'distance', type: 'number', default: ORBIT_DEFAULTS.distance, orbit: true, description: 'Camera distance from the hole in rs (= 1). The property follows the reader’s zoom.' },
  { attribute: 'inclination', property: 'inclination', type: 'number', default: ORBIT_DEFAULTS.inclination, orbit: true, description: 'Camera angle from the disk’s axis in degrees (90 is edge-on). The property follows the reader’s orbit.' },
  { attribute: 'azimuth', property: 'azimuth', type: 'number', default: ORBIT_DEFAULTS.azimuth, orbit: true, description: 'Camera angle about the axis in degrees. The property follows the reader’s orbit.' },
  { attribute: 'fov', property: 'fov', type: 'number', default: CAMERA_DEFAULTS.fov, description: 'Vertical field of view in degrees, in (0, 180).' },
  { attribute: 'quality', property: 'quality', type: 'string', default: DEFAULT_OPTIONS.quality, values: PRESET_NAMES, description: 'Quality preset.' },
  { attribute: 'motion', property: 'motion', type: 'string', default: 'static', values: CAMERA_MOTIONS, description: 'How the camera moves: hovering (static), on a circular orbit either way, falling in from far away (fall) or from rest where it is (drop); play() runs it along its path.' },
  { attribute: 'time-scale', property: 'timeScale', type: 'number', default: 1, description: 'How fast play() runs the camera along its path, relative to the disk’s own clock.' },
  { attribute: 'camera-model', property: 'cameraModel', type: 'string', default: null, values: CAMERA_MODELS, description: 'Camera model; unset: the preset’s own (static, except for seed), and the ZAMO with a spin.' },
  { attribute: 'spin', property: 'spin', type: 'number', default: DEFAULT_OPTIONS.spin, description: 'The hole’s spin a/M in (−1, 1); negative: it turns against the disk. 0 is a hole at rest (and compiles none of the Kerr code).' },
  { attribute: 'effects', property: 'effects', type: 'string', default: '', description: `Changes to the default effects: "-doppler -beaming", "none stars"; names: ${EFFECT_NAMES.join(', ')}.` },
  { attribute: 'exposure', property: 'exposure', type: 'number', default: DEFAULT_OPTIONS.exposure, description: 'Exposure before the tonemap.' },
  { attribute: 'time', property: 'time', type: 'number', default: null, description: 'Seconds: freezes the disk’s animation at that time; unset: the disk turns (still if the reader prefers reduced motion).' },
  { attribute: 'disk-outer', property: 'diskOuter', type: 'number', default: DISK_DEFAULTS.outer, description: 'Outer edge of the disk in rs.' },
  { attribute: 'output', property: 'output', type: 'string', default: DEFAULT_OPTIONS.output, values: OUTPUTS, description: 'What the pixels show: the picture, or each ray’s fate or direction (for tests).' },
  { attribute: 'pixel-ratio', property: 'pixelRatio', type: 'number', default: null, description: 'Drawing-buffer pixels per CSS pixel; unset: the device’s.' },
  { attribute: 'frame-budget', property: 'frameBudget', type: 'number', default: DEFAULT_FRAME_BUDGET_MS, description: 'Milliseconds of GPU work per submission: a frame that costs more is drawn in slices across animation frames (the page keeps scrolling meanwhile) and shown when complete; 0: whole frames.' },
  { attribute: 'memory-budget', property: 'memoryBudget', type: 'number', default: null, description: 'MiB of GPU memory that every view of the page may hold together (default 256), read from the first view that gives it unless the page called configure({ memoryBudget }); above it the views out of sight give their targets back and those in sight march their rays at a reduced internal scale.' },
  { attribute: 'antialias', property: 'antialias', type: 'boolean', default: false, description: 'Extra rays at the image’s edges (the shadow’s rim, the disk’s edges, the photon ring’s thin images).' },
  { attribute: 'sky-stars', property: 'skyStars', type: 'string', default: SKY_DEFAULTS.stars, values: SKY_STARS, byProperty: 'Array<{ direction: [number, number, number], magnitude: number, temperature: number }>', description: 'The stars: the Hipparcos catalogue (to magnitude 8, loaded beside the renderer), the procedural field, or (by property) a list of your own, in the renderer’s axes.' },
  { attribute: 'sky-galaxy', property: 'skyGalaxy', type: 'string', default: SKY_DEFAULTS.galaxy, values: SKY_GALAXIES, description: 'The Milky Way: the catalogue’s (d3-celestial’s contours) or the procedural band.' },
  { attribute: 'sky-orientation', property: 'skyOrientation', type: 'string', default: SKY_DEFAULTS.orientation, values: SKY_ORIENTATIONS, byProperty: 'number[][]', description: 'How the catalogue sits on the renderer’s axes: the galactic plane on the disk’s (the galactic centre behind the hole), the celestial equator on it, or (by property) a 3×3 rotation, renderer = M · equatorial.' },
  { attribute: 'controls', property: 'controls', type: 'string', default: 'cooperative', values: CONTROLS, description: 'cooperative: the page keeps plain wheel and vertical swipes; greedy: the view takes every gesture; none: a still picture with no listeners.' },
  { attribute: 'alt', property: 'alt', type: 'string', default: null, description: 'The view’s accessible name.' },
  { attribute: 'readout', property: 'readout', type: 'boolean', default: false, description: 'Shows the renderer’s readout (preset, steps per pixel, frame and GPU time, the GPU memory the view holds).' },
]);

/** The attributes whose change reconfigures the renderer. */
export const VIEW_ATTRIBUTES = Object.freeze(
  ATTRIBUTE_TABLE.filter((a) => !['controls', 'alt', 'readout', 'time-scale'].includes(a.attribute)).map((a) => a.attribute),
);
export const ORBIT_ATTRIBUTES = Object.freeze(ATTRIBUTE_TABLE.filter((a) => a.orbit).map((a) => a.attribute));

function number(name, text) {
  const value = Number(text);
  if (text === null || text.trim() === '' || !Number.isFinite(value)) {
    throw new TypeError(`<black-hole-view ${name}="${text}">: expected a number`);
  }
  return value;
}

/** `frame-budget`: milliseconds > 0, or 0 for whole frames (the renderer's null). */
function frameBudget(text) {
  const value = number('frame-budget', text);
  if (!(value >= 0)) throw new RangeError(`<black-hole-view frame-budget="${text}">: expected milliseconds ≥ 0 (0: whole frames)`);
  return value === 0 ? null : value;
}

/** The `controls` policy, or a RangeError naming the allowed ones. */
export function parseControls(text) {
  if (text === null) return 'cooperative';
  if (!CONTROLS.includes(text)) throw new RangeError(`<black-hole-view controls="${text}">: expected ${quoted(CONTROLS)}`);
  return text;
}

/**
 * `effects` lists changes to the defaults: "name" turns a switch on, "-name"
 * turns it off, "none" and "all" reset every switch first, e.g. "none stars".
 */
export function parseEffects(text) {
  const effects = { ...EFFECT_DEFAULTS };
  for (const token of text.trim().split(/[\s,]+/).filter(Boolean)) {
    if (token === 'none' || token === 'all') {
      for (const name of EFFECT_NAMES) effects[name] = token === 'all';
      continue;
    }
    const off = token.startsWith('-');
    const name = off ? token.slice(1) : token;
    if (!EFFECT_NAMES.includes(name)) {
      throw new RangeError(
        `<black-hole-view effects="${text}">: unknown effect "${name}"; expected 'all', 'none' or (optionally with '-') one of ${EFFECT_NAMES.join(', ')}`,
      );
    }
    effects[name] = !off;
  }
  return effects;
}

/** `memory-budget`: MiB, checked by the renderer's rule, in words that name the attribute. */
const memoryBudget = (text) => checkMemoryBudget(number('memory-budget', text), `<black-hole-view memory-budget="${text}">`);

/** Attributes read by a parser of their own; the rest by their table type. */
const PARSERS = { effects: parseEffects, 'frame-budget': frameBudget, 'memory-budget': memoryBudget, controls: parseControls };
const ROWS = new Map(ATTRIBUTE_TABLE.map((row) => [row.attribute, row]));

/**
 * One attribute's value: parsed from the element's attribute, or the table's
 * default where it is absent (a text default, the effects' '', parsed as the
 * attribute would be), so that removing an attribute restores its default.
 */
export function readAttribute(element, attribute) {
  const row = ROWS.get(attribute);
  if (!row) throw new RangeError(`readAttribute: <black-hole-view> has no attribute "${attribute}"`);
  const present = element.hasAttribute(attribute);
  if (row.type === 'boolean') return present;
  const parse = PARSERS[attribute] ?? (row.type === 'number' ? (text) => number(attribute, text) : (text) => text);
  if (present) return parse(element.getAttribute(attribute));
  return typeof row.default === 'string' ? parse(row.default) : row.default;
}

/** Reads every attribute the element knows; returns { view, options, timeScale } or throws. */
export function parseAttributes(element) {
  const value = (attribute) => readAttribute(element, attribute);
  const view = { distance: value('distance'), inclination: value('inclination'), azimuth: value('azimuth') };
  // Every option is given, defaults included, so that removing an attribute restores its default.
  const options = {
    camera: { fov: value('fov'), model: value('camera-model'), motion: value('motion'), velocity: undefined },
    quality: value('quality'),
    spin: value('spin'),
    output: value('output'),
    exposure: value('exposure'),
    time: value('time'),
    disk: { outer: value('disk-outer') },
    effects: value('effects'),
    pixelRatio: value('pixel-ratio'),
    frameBudget: value('frame-budget'),
    memoryBudget: value('memory-budget'),
    antialias: value('antialias'),
    sky: { stars: element.byProperty?.skyStars ?? value('sky-stars'), galaxy: value('sky-galaxy'), orientation: element.byProperty?.skyOrientation ?? value('sky-orientation') },
  };
  value('controls');
  const timeScale = value('time-scale');
  if (!(timeScale >= 0)) throw new RangeError(`<black-hole-view time-scale="${element.getAttribute('time-scale')}">: expected a number ≥ 0`);
  return { view, options, timeScale };
}

/** The element's events (all also documented in the README), with the type of their detail. */
export const ELEMENT_EVENTS = Object.freeze([
  { name: 'load', type: 'CustomEvent<{ programKey: string }>', description: 'The view’s programs are ready and it draws: once per program key (a first frame, or new effects or quality; presets of one march share their compiled programs).' },
  { name: 'black-hole-ready', type: 'CustomEvent<{ programKey: string }>', description: 'The same moment as load, under the element’s own name.' },
  { name: 'error', type: 'ErrorEvent', description: 'Bad attributes, no WebGL2, or a shader that failed; event.error is the Error, event.message its text (also shown in the view).' },
  { name: 'black-hole-error', type: 'CustomEvent<Error>', description: 'The same moment as error; detail is the Error.' },
  { name: 'camera-change', type: 'CustomEvent<{ distance: number, inclination: number, azimuth: number, source: \'user-interaction\' | \'none\' | \'motion\' }>', description: 'The camera moved: by the reader (source "user-interaction"), by an attribute or property (source "none"), or along its path under play() (source "motion").' },
  { name: 'black-hole-camera', type: 'CustomEvent<{ distance: number, inclination: number, azimuth: number }>', description: 'The reader moved the camera (drag, pinch, Ctrl + wheel, keys).' },
  { name: 'motion-end', type: 'CustomEvent<{ distance: number }>', description: 'A fall run by play() reached its end and stopped there: \'fall\' at r = 0.05, through the horizon; \'drop\' at r = 1.05.' },
  { name: 'black-hole-context-lost', type: 'CustomEvent<null>', description: 'The page’s WebGL context (every view’s) was lost; the view says so and draws again, unasked, once the browser restores it.' },
  { name: 'black-hole-context-restored', type: 'CustomEvent<null>', description: 'The context is back and the view’s programs compiled again; it draws its frame.' },
]);

/** The shadow parts a page can style with ::part(). */
export const ELEMENT_PARTS = Object.freeze([
  { name: 'view', description: 'The focusable picture (role img), holding the canvas.' },
  { name: 'canvas', description: 'The WebGL2 canvas.' },
  { name: 'hint', description: 'The short gesture hint (“Ctrl + scroll to zoom”).' },
  { name: 'message', description: 'The error message box.' },
  { name: 'readout', description: 'The renderer readout (with the readout attribute).' },
]);

/**
 * Every attribute a property of `prototype` too (the element's): numbers read
 * back as numbers (the orbit's as the reader leaves them), strings as
 * strings, booleans by presence. Setting an orbit attribute to the text it
 * already holds, after the reader has moved on, goes back to it.
 */
export function defineAttributeProperties(prototype) {
  for (const a of ATTRIBUTE_TABLE) {
    Object.defineProperty(prototype, a.property, {
      configurable: true,
      enumerable: true,
      get() {
        if (a.byProperty && this.byProperty?.[a.property] !== undefined) return this.byProperty[a.property];
        if (a.type === 'boolean') return this.hasAttribute(a.attribute);
        if (a.orbit && this.view) return this.view[a.property];
        const text = this.getAttribute(a.attribute);
        if (text === null) return a.default;
        return a.type === 'number' ? Number(text) : text;
      },
      set(value) {
        if (a.byProperty) {
          // An array is held as it is (no attribute can say it); a string goes back to the attribute.
          this.byProperty = { ...this.byProperty, [a.property]: Array.isArray(value) ? value : undefined };
          if (Array.isArray(value)) {
            if (this.hasAttribute(a.attribute)) this.removeAttribute(a.attribute);
            else if (this.isConnected) this.configure(new Set());
            return;
          }
        }
        if (a.type === 'boolean') {
          this.toggleAttribute(a.attribute, Boolean(value));
          return;
        }
        if (value === null || value === undefined) this.removeAttribute(a.attribute);
        else this.setAttribute(a.attribute, String(value));
        // The attribute may already hold this text while the reader has moved on: go back to it.
        const wanted = value === null || value === undefined ? a.default : Number(value);
        if (a.orbit && this.view && this.isConnected && Number.isFinite(wanted) && this.view[a.property] !== wanted) {
          this.configure(new Set([a.attribute]));
        }
      },
    });
  }
}
