// A frame cut into slices that each fit a time budget. One long draw call
// holds the GPU, and with it the browser's compositor (the page cannot scroll
// until it ends), so a renderer with a frame budget draws bands of rows, one
// band per call, never more than one band in flight: a fence tells when the
// GPU is done with it, and the time it took teaches the next band's height.
// Costs are learnt per kind of pass (a geometry pass costs more per pixel than
// a shading pass). Views on one context share its flight: one band in flight
// for all of them, or each band's fence would wait on the others' work and
// teach its view a cost that is theirs.

/** The budget the element gives each submission unless told otherwise, ms. */
export const DEFAULT_FRAME_BUDGET_MS = 30;
/** The first band of a pass whose cost is not known yet, in rows. */
const FIRST_ROWS = 16;

/**
 * The band on the GPU of one context: busy() while it runs; once done, the
 * time it took goes to the `learn` its submit() was given.
 */
export function createFlight(gl) {
  let inFlight = null;
  return {
    busy() {
      if (!inFlight) return false;
      if (gl.getSyncParameter(inFlight.sync, gl.SYNC_STATUS) !== gl.SIGNALED) return true;
      // An upper bound of the band's cost: it is noticed only when the page next asks.
      const { learn, submitted } = inFlight;
      gl.deleteSync(inFlight.sync);
      inFlight = null;
      learn(performance.now() - submitted);
      return false;
    },
    /** Fences what was just submitted and flushes, so that the GPU starts now. */
    submit(learn) {
      const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      gl.flush();
      inFlight = { sync, learn, submitted: performance.now() };
    },
    dispose() {
      if (inFlight) gl.deleteSync(inFlight.sync);
      inFlight = null;
    },
  };
}

/** A renderer's slices: its learnt costs, its bands in `flight` (its context's; its own unless shared). */
export function createSliceScheduler(gl, sharedFlight = null) {
  const msPerPixel = new Map(); // kind → learnt cost
  const flight = sharedFlight ?? createFlight(gl);
  const learnFrom = (work, estimates) => (elapsed) => {
    const allKnown = estimates.every((e) => e !== undefined);
    const total = allKnown ? estimates.reduce((a, b) => a + b, 0) : work.reduce((sum, [, pixels]) => sum + pixels, 0);
    for (const [i, [kind, pixels]] of work.entries()) {
      const share = (allKnown ? estimates[i] : pixels) / total;
      const sample = (elapsed * share) / pixels;
      const known = msPerPixel.get(kind);
      msPerPixel.set(kind, known === undefined ? sample : 0.5 * known + 0.5 * sample);
    }
  };
  return {
    /** True while the last submitted band (any view's, on a shared context) is still on the GPU: then nothing more should be sent. */
    busy: () => flight.busy(),
    /** The learnt cost of `pixels` pixels of `kind`, ms; undefined before anything was learnt. */
    cost(kind, pixels) {
      const k = msPerPixel.get(kind);
      return k === undefined ? undefined : k * pixels;
    },
    /** How many rows of `kind`, `width` pixels wide, fit `budgetMs` (at most `rowsLeft`; at most twice the last band). */
    rows(kind, width, budgetMs, rowsLeft, lastRows = 0) {
      const k = msPerPixel.get(kind);
      let rows = k === undefined ? FIRST_ROWS : Math.floor(budgetMs / (k * width));
      if (lastRows) rows = Math.min(rows, 2 * lastRows);
      return Math.max(1, Math.min(rowsLeft, rows));
    },
    /** After submitting work [[kind, pixels], …]: fence it and flush, so that the GPU starts now. */
    submitted(work) {
      flight.submit(learnFrom(work, work.map(([kind, pixels]) => this.cost(kind, pixels))));
    },
    dispose() {
      if (!sharedFlight) flight.dispose(); // a shared flight is the context's
      msPerPixel.clear();
    },
  };
}
