// The page's parameters, declared once: their controls and the URL state are
// generated from this table, so every view of the page is a link.

import { PRESET_NAMES } from '../physics/presets.js';

export const PARAMETERS = [
  { name: 'quality', label: 'Quality preset', type: 'select', default: 'default', options: PRESET_NAMES, group: 'controls' },
  { name: 'doppler', label: 'Doppler shift', type: 'toggle', default: true, group: 'shift-controls' },
  { name: 'beaming', label: 'Beaming (g³)', type: 'toggle', default: true, group: 'shift-controls' },
  { name: 'gravitationalRedshift', label: 'Gravitational redshift', type: 'toggle', default: true, group: 'shift-controls' },
];

const parse = (p, text) => {
  if (text === null) return p.default;
  if (p.type === 'toggle') return text === '1' ? true : text === '0' ? false : p.default;
  return p.options.includes(text) ? text : p.default;
};
const format = (p, value) => (p.type === 'toggle' ? (value ? '1' : '0') : value);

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

/** A labelled control for a parameter (a <select> or a checkbox), calling onChange(value). */
export function control(parameter, value, onChange) {
  const label = document.createElement('label');
  label.className = 'control';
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
