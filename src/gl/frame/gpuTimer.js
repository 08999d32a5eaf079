// GPU time per frame where the browser offers EXT_disjoint_timer_query_webgl2
// (results arrive a few frames late and are dropped after a disjoint event);
// elsewhere `available` is false and frame timing is all there is.

export function createGpuTimer(gl) {
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  const pending = [];
  let lastMs = null;
  return {
    get available() {
      return Boolean(ext);
    },
    /** Milliseconds of the latest frame whose result has arrived, or null. */
    get lastMs() {
      return lastMs;
    },
    begin() {
      if (!ext) return null;
      const query = gl.createQuery();
      gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
      return query;
    },
    end(query) {
      if (!query) return;
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      pending.push(query);
    },
    /** Collects finished queries; call once a frame. */
    poll() {
      if (!ext) return;
      const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT);
      while (pending.length && gl.getQueryParameter(pending[0], gl.QUERY_RESULT_AVAILABLE)) {
        const query = pending.shift();
        if (!disjoint) lastMs = gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6;
        gl.deleteQuery(query);
      }
    },
    dispose() {
      for (const query of pending.splice(0)) gl.deleteQuery(query);
    },
  };
}
