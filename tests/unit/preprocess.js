// A small GLSL preprocessor for the tests: #define, #ifdef, #ifndef, #if and
// #elif over defined(X) with !, && and ||, #else, #endif. It shows what the
// compiler is handed once the scene's defines have removed what is switched off.

function evaluate(expression, defined) {
  const js = expression
    .replace(/defined\s*\(\s*(\w+)\s*\)/g, (_, name) => String(defined.has(name)))
    .replace(/\/\/.*$/, '')
    .trim();
  if (!/^[\s!&|()truefals]*$/.test(js)) throw new Error(`preprocess: cannot evaluate #if ${expression}`);
  return Function(`"use strict"; return (${js});`)();
}

export function preprocess(source) {
  const defined = new Set();
  const out = [];
  // Each frame: { active, taken, parentActive } for one #if … #endif.
  const stack = [];
  const active = () => stack.every((f) => f.active);
  for (const line of source.split('\n')) {
    const directive = line.match(/^\s*#\s*(\w+)\s*(.*)$/);
    if (!directive) {
      if (active()) out.push(line);
      continue;
    }
    const [, word, rest] = directive;
    const name = rest.split(/\s|\/\//)[0];
    if (word === 'ifdef' || word === 'ifndef' || word === 'if') {
      const value = word === 'ifdef' ? defined.has(name) : word === 'ifndef' ? !defined.has(name) : evaluate(rest, defined);
      stack.push({ active: value, taken: value });
    } else if (word === 'elif') {
      const frame = stack.at(-1);
      frame.active = !frame.taken && evaluate(rest, defined);
      frame.taken ||= frame.active;
    } else if (word === 'else') {
      const frame = stack.at(-1);
      frame.active = !frame.taken;
      frame.taken = true;
    } else if (word === 'endif') {
      stack.pop();
    } else if (active()) {
      if (word === 'define') defined.add(name);
      out.push(line);
    }
  }
  if (stack.length) throw new Error('preprocess: unterminated #if');
  return { text: out.join('\n'), defined };
}
