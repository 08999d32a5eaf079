// Joins the small GLSL files of shaders/ into one program source. Each file is
// valid GLSL on its own terms; `#include "name.glsl"` lines are replaced by
// the named file, once, and an unknown name fails loudly.

import { preamble } from './defines.js';

const files = import.meta.glob('../../../shaders/*.{glsl,frag,vert}', { query: '?raw', import: 'default', eager: true });

/** The shader sources by file name ('main.frag', 'disk.glsl', …). */
export const SHADER_FILES = Object.freeze(
  Object.fromEntries(Object.entries(files).map(([path, text]) => [path.slice(path.lastIndexOf('/') + 1), text])),
);

const INCLUDE = /^[ \t]*#include[ \t]+"([^"]+)"[ \t]*$/gm;

/** Resolve the includes of `name` from `sources`; each file is pasted at most once. */
export function resolveIncludes(name, sources = SHADER_FILES, seen = new Set()) {
  if (!(name in sources)) {
    throw new Error(`shader include: no file "${name}"; available: ${Object.keys(sources).sort().join(', ')}`);
  }
  seen.add(name);
  return sources[name].replace(INCLUDE, (line, inner) => {
    if (seen.has(inner)) return `// (${inner} already included)`;
    return `// begin ${inner}\n${resolveIncludes(inner, sources, seen)}\n// end ${inner}`;
  });
}

/** The complete fragment source: the define header, then main.frag with its includes. */
export function fragmentSource(header, sources = SHADER_FILES) {
  return header + resolveIncludes('main.frag', sources);
}

export const vertexSource = (sources = SHADER_FILES) => sources['fullscreen.vert'];

/** The rays pass's vertex source (rays.vert): the same define header, then the file with its includes. */
export const raysVertexSource = (header, sources = SHADER_FILES) => header + resolveIncludes('rays.vert', sources);

/** A bake program's fragment source: the preamble, the defines its noise needs (a name or a list), then `file`. */
export const bakeSource = (defines, file, sources = SHADER_FILES) =>
  `${preamble()}${[defines].flat().map((name) => `#define ${name}\n`).join('')}${resolveIncludes(file, sources)}`;
