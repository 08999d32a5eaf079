// <black-hole-view> attribute strings → renderer options, with errors that
// name the attribute and what it accepts.

import { EFFECT_DEFAULTS, EFFECT_NAMES } from './options.js';

/** The element's orbit defaults: the classic view of createBlackHole(). */
export const VIEW_DEFAULTS = Object.freeze({ distance: 20, inclination: 85, azimuth: 0 });

export const VIEW_ATTRIBUTES = Object.freeze([
  'quality', 'output', 'camera-model', 'fov', 'distance', 'inclination', 'azimuth',
  'exposure', 'time', 'disk-outer', 'effects', 'pixel-ratio',
]);

function number(name, text) {
  const value = Number(text);
  if (text === null || text.trim() === '' || !Number.isFinite(value)) {
    throw new TypeError(`<black-hole-view ${name}="${text}">: expected a number`);
  }
  return value;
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

/** Reads every attribute the element knows; returns { view, options } or throws. */
export function parseAttributes(element) {
  const get = (name) => element.getAttribute(name);
  const has = (name) => element.hasAttribute(name);
  const view = {
    distance: has('distance') ? number('distance', get('distance')) : VIEW_DEFAULTS.distance,
    inclination: has('inclination') ? number('inclination', get('inclination')) : VIEW_DEFAULTS.inclination,
    azimuth: has('azimuth') ? number('azimuth', get('azimuth')) : VIEW_DEFAULTS.azimuth,
  };
  const options = { camera: {} };
  if (has('fov')) options.camera.fov = number('fov', get('fov'));
  if (has('camera-model')) options.camera.model = get('camera-model');
  if (has('quality')) options.quality = get('quality');
  if (has('output')) options.output = get('output');
  if (has('exposure')) options.exposure = number('exposure', get('exposure'));
  if (has('time')) options.time = number('time', get('time'));
  if (has('disk-outer')) options.disk = { outer: number('disk-outer', get('disk-outer')) };
  if (has('effects')) options.effects = parseEffects(get('effects'));
  if (has('pixel-ratio')) options.pixelRatio = number('pixel-ratio', get('pixel-ratio'));
  return { view, options };
}
