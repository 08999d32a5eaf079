// A Vite plugin: `import data from 'virtual:figure-data'` gives the figures'
// fixed numbers (figures/baked.js), computed in Node when the page is built,
// so that the page ships them instead of integrating them as figures mount.
// The physics core is plain ES modules and runs here as it runs in the page.
// Under `vite` (dev) the value is computed once per server start.

import path from 'node:path';
import { pathToFileURL } from 'node:url';

const VIRTUAL = 'virtual:figure-data';
const RESOLVED = `\0${VIRTUAL}`;

export function figureData() {
  let text = null;
  return {
    name: 'figure-data',
    resolveId(id) {
      return id === VIRTUAL ? RESOLVED : null;
    },
    async load(id) {
      if (id !== RESOLVED) return null;
      if (text === null) {
        const { bakeFigureData } = await import(pathToFileURL(path.resolve('figures/baked.js')).href);
        text = bakeFigureData();
      }
      // JSON.parse of one string literal parses faster than the same object as a literal.
      return `export default JSON.parse(${JSON.stringify(text)});\n`;
    },
  };
}
