// Code shown on the page is cut from the real shader sources at build time
// (Vite inlines them), so it cannot drift from what runs:
// <code data-excerpt="plane.glsl#rk4Step"> receives that function, whole.

import { SHADER_FILES } from '../gl/program/shaderSource.js';

/** The text of function `name` in `source`: its signature line through its closing brace. */
export function extractFunction(source, name) {
  const start = source.search(new RegExp(`^[\\w ]+\\b${name}\\s*\\(`, 'm'));
  if (start < 0) throw new Error(`excerpt: no function ${name}`);
  let depth = 0;
  for (let i = source.indexOf('{', start); i < source.length; i++) {
    if (source[i] === '{') depth++;
    if (source[i] === '}' && --depth === 0) return source.slice(start, i + 1);
  }
  throw new Error(`excerpt: unbalanced braces in ${name}`);
}

export function fillExcerpts(root = document) {
  for (const el of root.querySelectorAll('[data-excerpt]')) {
    const [file, name] = el.dataset.excerpt.split('#');
    if (!(file in SHADER_FILES)) throw new Error(`excerpt: no shader file ${file}`);
    el.textContent = extractFunction(SHADER_FILES[file], name);
  }
}
