// A frame cut into slices that each fit a time budget. One long draw call
// holds the GPU, and with it the browser's compositor (the page cannot scroll
// until it ends), so a renderer with a frame budget draws bands of rows, one
// band per call, never more than one band in flight: a fence tells when the
// GPU is done with it, and the time it took teaches the next band's height.
// Costs are learnt per kind of pass (a geometry pass costs more per pixel than
// a shading pass).

/** The budget the element gives each submission unless told otherwise, ms. */
export const DEFAULT_FRAME_BUDGET_MS = 30;
/** The first band of a pass whose cost is not known yet, in rows. */
const FIRST_ROWS = 16;

export function createSliceScheduler(gl) {
  const msPerPixel = new Map(); // kind → learnt cost
  let inFlight = null;
  return {
    /** True while the last submitted band is still on the GPU (then nothing more should be sent). */
    busy() {
      if (!inFlight) return false;
      if (gl.getSyncParameter(inFlight.sync, gl.SYNC_STATUS) !== gl.SIGNALED) return true;
      // An upper bound of the band's cost: it is noticed only when the page next asks.
      const elapsed = performance.now() - inFlight.submitted;
      const { work, estimates } = inFlight;
      const allKnown = estimates.every((e) => e !== undefined);
      const total = allKnown ? estimates.reduce((a, b) => a + b, 0) : work.reduce((sum, [, pixels]) => sum + pixels, 0);
      for (const [i, [kind, pixels]] of work.entries()) {
        const share = (allKnown ? estimates[i] : pixels) / total;
        const sample = (elapsed * share) / pixels;
        const known = msPerPixel.get(kind);
        msPerPixel.set(kind, known === undefined ? sample : 0.5 * known + 0.5 * sample);
      }
      gl.deleteSync(inFlight.sync);
      inFlight = null;
      return false;
    },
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
      const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      gl.flush();
      const estimates = work.map(([kind, pixels]) => this.cost(kind, pixels));
      inFlight = { sync, work, estimates, submitted: performance.now() };
    },
    dispose() {
      if (inFlight) gl.deleteSync(inFlight.sync);
      inFlight = null;
      msPerPixel.clear();
    },
  };
}
