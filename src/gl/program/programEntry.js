// One program the renderer draws with, as its cache holds it: compiled in the
// background (KHR_parallel_shader_compile where the browser has it), polled
// by frames, and awaited by `ready`. The renderer's program cache (program.js)
// keys these by their define header.

import { createProgramInfoFromProgram } from 'twgl.js';
import { startProgram } from './program.js';
import { fragmentSource } from './shaderSource.js';

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());
const nextFrame = (fn) => (typeof requestAnimationFrame === 'function' ? requestAnimationFrame(fn) : setTimeout(fn, 16));

/**
 * { key, header, program, programInfo, error, compileMs, poll(), ready } for
 * `defines` ({ header, key }) and a vertex source. poll() says whether the
 * compile has finished (and takes its result); `ready` resolves to `value`, or
 * rejects with the compile error, or once `isDisposed()` says the renderer is gone.
 */
export function createProgramEntry(gl, defines, vertex, { parallel, isDisposed, value }) {
  const started = now();
  const entry = { key: defines.key, header: defines.header, program: null, programInfo: null, error: null };
  const handle = startProgram(gl, vertex, fragmentSource(defines.header), parallel);
  const settle = () => {
    try {
      entry.program = handle.finish();
      entry.programInfo = createProgramInfoFromProgram(gl, entry.program);
      entry.compileMs = now() - started;
    } catch (error) {
      entry.error = error; // finish() has deleted the program already
      entry.program = null;
    }
  };
  entry.program = handle.program;
  entry.poll = () => {
    if (entry.programInfo || entry.error) return true;
    if (!handle.isDone()) return false;
    settle();
    return true;
  };
  entry.ready = new Promise((resolve, reject) => {
    const check = () => {
      if (isDisposed()) return reject(new Error('createBlackHole: disposed before the program was ready'));
      if (!entry.poll()) return nextFrame(check);
      if (entry.error) return reject(entry.error);
      return resolve(value);
    };
    check();
  });
  entry.ready.catch(() => {}); // observed through renderer.ready; no unhandled rejection here
  return entry;
}
