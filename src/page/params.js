// The page's parameters, declared once: their controls and the URL state are
// generated from this table, so every view of the page is a link.

import { PRESET_NAMES } from '../physics/presets.js';

export const PARAMETERS = [
  { name: 'quality', label: 'Quality preset', default: 'default', options: PRESET_NAMES },
];

/** The state in the URL's query, falling back to the defaults for anything missing or invalid. */
export function readState(search = location.search) {
  const query = new URLSearchParams(search);
  return Object.fromEntries(
    PARAMETERS.map((p) => {
      const value = query.get(p.name);
      return [p.name, p.options.includes(value) ? value : p.default];
    }),
  );
}

/** Writes the state into the URL (defaults left out), without a new history entry. */
export function writeState(state) {
  const query = new URLSearchParams();
  for (const p of PARAMETERS) if (state[p.name] !== p.default) query.set(p.name, state[p.name]);
  const search = query.toString();
  history.replaceState(null, '', `${location.pathname}${search ? `?${search}` : ''}${location.hash}`);
}

/** A labelled <select> for a parameter, calling onChange(value). */
export function control(parameter, value, onChange) {
  const label = document.createElement('label');
  label.className = 'control';
  label.textContent = `${parameter.label} `;
  const select = document.createElement('select');
  select.name = parameter.name;
  select.setAttribute('aria-label', parameter.label);
  for (const option of parameter.options) select.append(new Option(option, option, false, option === value));
  select.addEventListener('change', () => onChange(select.value));
  label.append(select);
  return label;
}
