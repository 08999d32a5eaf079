// The page's parameters, declared once: their controls and the URL state are
// generated from this table, so every view of the page is a link.

import { PRESET_NAMES } from '../physics/presets.js';
import { ORBIT_DEFAULTS, ORBIT_LIMITS } from '../physics/orbit.js';

export const PARAMETERS = [
  { name: 'quality', label: 'Quality preset', type: 'select', default: 'default', options: PRESET_NAMES, group: 'controls' },
  // 0.998: Thorne's limit for a hole spun up by its own disk (the hero's spin is 0 with a preset that cannot draw one: takesSpin in src/physics/scene.js).
  { name: 'spin', label: 'Spin a/M', type: 'range', default: 0, min: -0.998, max: 0.998, step: 0.01, fineStep: 0.001, fineWithin: 0, unit: '', group: 'controls' },
  { name: 'doppler', label: 'Doppler shift', type: 'toggle', default: true, group: 'shift-controls' },
  { name: 'beaming', label: 'Beaming (g³)', type: 'toggle', default: true, group: 'shift-controls' },
  { name: 'gravitationalRedshift', label: 'Gravitational redshift', type: 'toggle', default: true, group: 'shift-controls' },
  // Arrow keys step by `step`, and by `fineStep` within `fineWithin` of 1, where the fate flips.
  { name: 'b', label: 'Impact parameter b/bc', type: 'range', default: 1.05, min: 0.2, max: 2.5, step: 0.01, fineStep: 0.0005, fineWithin: 0.05, unit: 'bc', group: 'impact-controls' },
  { name: 'height', label: 'Camera height above the disk', type: 'range', default: 1.2, min: 0.2, max: 4, step: 0.1, fineStep: 0.1, fineWithin: 0, unit: 'rs', group: 'side-controls' },
  { name: 'v', label: 'Source speed v/c', type: 'range', default: 0.5, min: 0, max: 0.95, step: 0.01, fineStep: 0.01, fineWithin: 0, unit: 'c', group: 'doppler-controls' },
  { name: 'kerrInclination', label: 'Inclination of the view (90° is edge on)', type: 'range', default: 90, min: 5, max: 90, step: 1, fineStep: 1, fineWithin: 0, unit: '°', group: 'kerr-shadow-controls' },
  { name: 'inclination', label: 'Camera inclination from the disk’s axis (90° is edge on)', type: 'range', default: 70, min: 5, max: 89, step: 1, fineStep: 1, fineWithin: 0, unit: '°', group: 'disk-map-controls' },
  // Where Figure 19's falling camera is, from outside down to the end of its fall (figures/horizon.js).
  // `reversed`: the slider runs from 3 rs on the left inwards to the right, as the fall and the figure's plot do.
  { name: 'fallRadius', label: 'Radius of the falling camera r', type: 'range', default: 3, min: 0.05, max: 3, step: 0.01, fineStep: 0.01, fineWithin: 0, unit: 'rs', reversed: true, group: 'horizon-controls' },
  { name: 'lensDistance', label: 'Camera distance r₀', type: 'select', default: '20', options: ['20', '100', '1000', '10000'], group: 'lens-controls' },
  // The main renderer's camera, set by orbiting it (no control of its own): in the URL so a view can be shared.
  { name: 'distance', label: 'Camera distance', type: 'range', default: ORBIT_DEFAULTS.distance, ...ORBIT_LIMITS.distance, group: null },
  { name: 'elevation', label: 'Camera inclination from the axis', type: 'range', default: ORBIT_DEFAULTS.inclination, ...ORBIT_LIMITS.inclination, group: null },
  { name: 'azimuth', label: 'Camera azimuth', type: 'range', default: ORBIT_DEFAULTS.azimuth, min: -360, max: 360, group: null },
];

const parse = (p, text) => {
  if (text === null) return p.default;
  if (p.type === 'toggle') return text === '1' ? true : text === '0' ? false : p.default;
  if (p.type === 'range') {
    const value = Number(text);
    return Number.isFinite(value) ? Math.min(p.max, Math.max(p.min, value)) : p.default;
  }
  return p.options.includes(text) ? text : p.default;
};
const format = (p, value) => (p.type === 'toggle' ? (value ? '1' : '0') : String(value));

/** The state in the URL's query, falling back to the defaults for anything missing or invalid. */
export function readState(search = location.search) {
  const query = new URLSearchParams(search);
  return Object.fromEntries(PARAMETERS.map((p) => [p.name, parse(p, query.get(p.name))]));
}

/** Writes the state into the URL (defaults left out), without a new history entry. */
export function writeState(state) {
  const query = new URLSearchParams();
  for (const p of PARAMETERS) if (state[p.name] !== p.default) query.set(p.name, format(p, state[p.name]));
  const search = query.toString();
  history.replaceState(null, '', `${location.pathname}${search ? `?${search}` : ''}${location.hash}`);
}

/** The keyboard step of a range parameter at `value`: fine near the parameter's sensitive point. */
export const keyStep = (p, value) => (Math.abs(value - 1) < p.fineWithin ? p.fineStep : p.step);

function rangeControl(parameter, value, onChange, label) {
  const input = Object.assign(document.createElement('input'), {
    type: 'range', name: parameter.name, min: parameter.min, max: parameter.max, step: 'any', value,
  });
  input.setAttribute('aria-label', parameter.label);
  if (parameter.reversed) input.dir = 'rtl'; // the larger values on the left
  input.addEventListener('input', () => onChange(Number(input.value)));
  input.addEventListener('keydown', (event) => {
    const arrow = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 }[event.key];
    if (!arrow) return;
    const direction = parameter.reversed && /Left|Right/.test(event.key) ? -arrow : arrow; // sideways keys move the knob their way
    event.preventDefault();
    const current = Number(input.value);
    const next = Math.min(parameter.max, Math.max(parameter.min, current + direction * keyStep(parameter, current)));
    input.value = String(Number((Math.round(next / parameter.fineStep) * parameter.fineStep).toFixed(6)));
    onChange(Number(input.value));
  });
  label.append(`${parameter.label} `, input);
  return label;
}

/** A labelled control for a parameter (a <select>, a checkbox or a slider), calling onChange(value). */
export function control(parameter, value, onChange) {
  const label = document.createElement('label');
  label.className = 'control';
  if (parameter.type === 'range') return rangeControl(parameter, value, onChange, label);
  if (parameter.type === 'toggle') {
    const box = Object.assign(document.createElement('input'), { type: 'checkbox', name: parameter.name, checked: value });
    box.addEventListener('change', () => onChange(box.checked));
    label.append(box, ` ${parameter.label}`);
    return label;
  }
  label.textContent = `${parameter.label} `;
  const select = document.createElement('select');
  select.name = parameter.name;
  select.setAttribute('aria-label', parameter.label);
  for (const option of parameter.options) select.append(new Option(option, option, false, option === value));
  select.addEventListener('change', () => onChange(select.value));
  label.append(select);
  return label;
}
