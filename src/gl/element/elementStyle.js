// <black-hole-view>'s shadow-DOM style. The view takes vertical pans for the
// page (touch-action: pan-y) unless controls="greedy" (none) or "none" (auto);
// parts (view, canvas, hint, message, readout) let a page restyle it, and its text
// takes the page's fonts where the page names them (--black-hole-font, --black-hole-font-mono).

export const ELEMENT_STYLE = `
:host { display: block; position: relative; aspect-ratio: 16 / 9; background: #000; contain: content; }
:host([hidden]) { display: none; }
.view { position: absolute; inset: 0; outline: none; touch-action: pan-y; }
.view[data-controls="greedy"] { touch-action: none; }
.view[data-controls="none"] { touch-action: auto; }
.view:focus-visible { box-shadow: inset 0 0 0 2px #8ab4ff; }
canvas { display: block; width: 100%; height: 100%; }
.hint { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; pointer-events: none;
  background: rgba(0, 0, 0, 0.55); color: #fff; font: 16px/1.4 var(--black-hole-font, system-ui, sans-serif); opacity: 0; transition: opacity 0.2s; }
.hint.shown { opacity: 1; }
@media (prefers-reduced-motion: reduce) { .hint { transition: none; } }
.message { position: absolute; inset: 0; display: none; align-items: center; justify-content: center; padding: 1em;
  color: #f3d9c4; font: 14px/1.4 var(--black-hole-font, system-ui, sans-serif); text-align: center; white-space: pre-wrap; }
:host([data-state="error"]) .message { display: flex; }
.readout { position: absolute; right: 0.5em; bottom: 0.5em; display: none; max-width: 16em; padding: 0.3em 0.6em;
  background: rgba(10, 10, 14, 0.8); color: #e9e4dc; border-radius: 4px; font: 12px/1.5 var(--black-hole-font-mono, ui-monospace, monospace); }
:host([readout]) .readout { display: block; }
:host([data-state="compiling"])::after { content: 'compiling…'; position: absolute; left: 0.6em; top: 0.5em;
  padding: 0.1em 0.5em; border-radius: 3px; background: rgba(10, 10, 14, 0.75); color: #e9e4dc; font: 12px var(--black-hole-font, system-ui, sans-serif); }
.readout summary { cursor: pointer; }
.readout dl { display: grid; grid-template-columns: auto auto; gap: 0 0.8em; margin: 0.3em 0 0; }
.readout dd { margin: 0; text-align: right; }
`;

let sheet;
/** The style as one constructable stylesheet shared by every view, or null where the browser has none (then an inline <style>). */
export function elementStyleSheet() {
  if (sheet === undefined) {
    const constructable = typeof CSSStyleSheet === 'function' && 'replaceSync' in CSSStyleSheet.prototype && typeof ShadowRoot === 'function' && 'adoptedStyleSheets' in ShadowRoot.prototype;
    sheet = constructable ? new CSSStyleSheet() : null;
    sheet?.replaceSync(ELEMENT_STYLE);
  }
  return sheet;
}
