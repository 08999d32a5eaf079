// Compiling and linking, with errors that show the offending source lines
// numbered, and a small least-recently-used cache of programs keyed by their
// define header.

/** A shader that failed to compile or link; `message` quotes the numbered source. */
export class ShaderCompileError extends Error {
  constructor(stage, log, source) {
    super(`${stage} failed:\n${log.trim()}\n${source ? numberedExcerpt(log, source) : ''}`);
    this.name = 'ShaderCompileError';
    this.stage = stage;
    this.log = log;
  }
}

/** The lines a GLSL error log names (`ERROR: 0:123: …`), each with two lines of context. */
export function numberedExcerpt(log, source, context = 2) {
  const lines = source.split('\n');
  const named = [...log.matchAll(/\d+:(\d+):/g)].map((m) => Number(m[1]));
  const wanted = new Set();
  for (const n of named) for (let k = n - context; k <= n + context; k++) if (k >= 1 && k <= lines.length) wanted.add(k);
  const show = wanted.size ? [...wanted].sort((a, b) => a - b) : lines.map((_, i) => i + 1);
  const width = String(lines.length).length;
  return show.map((n) => `${named.includes(n) ? '>' : ' '}${String(n).padStart(width)}| ${lines[n - 1]}`).join('\n');
}

function compileShader(gl, type, source) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return shader;
}

/**
 * Start compiling and linking; returns { program, isDone(), finish() }.
 * With KHR_parallel_shader_compile the driver compiles in the background and
 * isDone() can be polled without blocking; finish() checks the status (and
 * throws a ShaderCompileError) once done.
 */
export function startProgram(gl, vertexSource, fragmentSource, parallel) {
  const vs = compileShader(gl, gl.VERTEX_SHADER, vertexSource);
  const fs = compileShader(gl, gl.FRAGMENT_SHADER, fragmentSource);
  const program = gl.createProgram();
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.bindAttribLocation(program, 0, 'position');
  gl.linkProgram(program);
  const cleanup = () => {
    gl.deleteShader(vs);
    gl.deleteShader(fs);
  };
  return {
    program,
    isDone: () => !parallel || gl.getProgramParameter(program, parallel.COMPLETION_STATUS_KHR),
    finish() {
      if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
        let error;
        if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) error = new ShaderCompileError('fragment shader compile', gl.getShaderInfoLog(fs), fragmentSource);
        else if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) error = new ShaderCompileError('vertex shader compile', gl.getShaderInfoLog(vs), vertexSource);
        else error = new ShaderCompileError('program link', gl.getProgramInfoLog(program), '');
        cleanup();
        gl.deleteProgram(program);
        throw error;
      }
      cleanup();
      return program;
    },
  };
}

/**
 * How many compiled programs a renderer keeps: enough for every switch of one
 * section's controls (a split frame has three programs: geometry, shade, rays;
 * a shading-only switch changes two of them).
 */
export const PROGRAM_CACHE_SIZE = 12;

/**
 * A bounded map of compiled programs; the least recently used is deleted
 * beyond `capacity`, its entry marked `evicted` (on the page's shared context
 * another view may still hold it in its plan).
 */
export function createProgramCache(gl, capacity = PROGRAM_CACHE_SIZE) {
  const entries = new Map();
  return {
    get(key) {
      const entry = entries.get(key);
      if (entry) {
        entries.delete(key);
        entries.set(key, entry);
      }
      return entry;
    },
    set(key, entry) {
      entries.delete(key);
      entries.set(key, entry);
      while (entries.size > capacity) {
        const [oldKey, old] = entries.entries().next().value;
        entries.delete(oldKey);
        old.evicted = true; // a plan that holds it makes itself again (plan.js)
        if (old.program) gl.deleteProgram(old.program);
      }
    },
    get size() {
      return entries.size;
    },
    clear() {
      for (const entry of entries.values()) {
        entry.evicted = true;
        if (entry.program) gl.deleteProgram(entry.program);
      }
      entries.clear();
    },
  };
}
