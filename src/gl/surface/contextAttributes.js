// The WebGL2 context every renderer asks for, on its own canvas or the page's.

export const CONTEXT_ATTRIBUTES = Object.freeze({
  // An alpha channel the 'direction' output can use; colour frames write alpha = 1.
  alpha: true,
  premultipliedAlpha: false,
  antialias: false,
  depth: false,
  stencil: false,
  powerPreference: 'high-performance',
});

/** Thrown when the browser offers no WebGL2 context. */
export class WebGLUnavailableError extends Error {
  constructor() {
    super('WebGL2 is not available in this browser (or is disabled); the black hole renderer needs it.');
    this.name = 'WebGLUnavailableError';
  }
}
