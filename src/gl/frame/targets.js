// Two small things the renderer keeps on its context: the offscreen picture
// a sliced frame is drawn into before it is shown, and the occlusion query
// that tells whether the rays pass draws anything for the geometry at hand.

/** An RGBA8 target at the canvas's size; show() copies it to where the picture goes. */
export function createFrameTarget(gl) {
  let target = null; // { framebuffer, texture, width, height }
  const free = () => {
    if (!target) return;
    gl.deleteFramebuffer(target.framebuffer);
    gl.deleteTexture(target.texture);
    target = null;
  };
  return {
    /** The framebuffer to draw into, width × height (made again at another size). */
    ensure(width, height) {
      if (target && target.width === width && target.height === height) return target.framebuffer;
      free();
      const texture = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, texture);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, width, height);
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      target = { framebuffer, texture, width, height };
      return framebuffer;
    },
    /** Copies the finished picture into `destination` (null: the canvas). */
    show(destination = null) {
      const { framebuffer, width, height } = target;
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, framebuffer);
      gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, destination);
      gl.blitFramebuffer(0, 0, width, height, 0, 0, width, height, gl.COLOR_BUFFER_BIT, gl.NEAREST);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    },
    /** GPU memory the picture holds (RGBA8), while it is allocated. */
    get bytes() {
      return target ? target.width * target.height * 4 : 0;
    },
    dispose: free,
  };
}

/**
 * Whether any pixel needs the rays pass, per key (what the geometry targets
 * hold and the rays program): the first whole rays pass for a key is wrapped
 * in an occlusion query, whose answer arrives a few frames later.
 */
export function createRaysQuery(gl) {
  let state = { key: null, needed: true, query: null };
  const drop = () => {
    if (state.query) gl.deleteQuery(state.query);
  };
  return {
    /** true / false once the query about `key` has answered, else undefined. */
    needed(key) {
      if (state.key !== key) return undefined;
      if (state.query && gl.getQueryParameter(state.query, gl.QUERY_RESULT_AVAILABLE)) {
        state.needed = gl.getQueryParameter(state.query, gl.QUERY_RESULT) > 0;
        gl.deleteQuery(state.query);
        state.query = null;
      }
      return state.query ? undefined : state.needed;
    },
    /** Around a whole rays pass: asks about `key` unless it has been asked already; call end() after the draw. */
    begin(key) {
      if (state.key === key) return false;
      drop();
      state = { key, needed: true, query: gl.createQuery() };
      gl.beginQuery(gl.ANY_SAMPLES_PASSED_CONSERVATIVE, state.query);
      return true;
    },
    end() {
      gl.endQuery(gl.ANY_SAMPLES_PASSED_CONSERVATIVE);
    },
    dispose() {
      drop();
      state = { key: null, needed: true, query: null };
    },
  };
}
