// A renderer's stats (types/index.d.ts, RendererStats): what a page can read
// of the frames it draws. The renderer, the frame drawer and the sky's state
// each fill their part.

/**
 * frameMs: a one-off render() to completion, the loop's smoothed frame interval, or
 * under advance() a sliced frame's time from its first slice to the canvas;
 * gpuMs: the GPU's own time for a recent frame where a timer query exists, else null;
 * path: 'split' (geometry + shading passes) or 'single', pathReason why single;
 * bytesHeld: GPU memory the renderer holds alone; sharedBytes: the textures the page's views share; internalScale: the geometry pass's (a memory budget's);
 * geometryPasses / skyPasses / shadingPasses / raysPasses: passes run so far; slices: submissions of the last frame shown;
 * sky: what the stars are ('catalog', 'loading' while the catalogue loads, 'unavailable' if it could not,
 * 'procedural', 'list'), skyError why it is unavailable, stars how many are drawn.
 */
export const createStats = () => ({
  frameMs: 0, gpuMs: null, compileMs: 0, programKey: '', quality: '', cameraModel: '', width: 0, height: 0, frames: 0, contextLost: false,
  path: '', pathReason: null, frameKind: '', bytesHeld: 0, sharedBytes: 0, internalScale: 1, geometryPasses: 0, skyPasses: 0, shadingPasses: 0, raysPasses: 0, slices: 0, antialias: false,
  sky: '', skyError: null, stars: 0,
});

/** What `frame` (frame.js's prepare()) of `scene` is, said in `stats` as soon as it starts (a sliced frame shows later). */
export function describeFrame(stats, frame, scene, programKey) {
  const { plan, width, height } = frame;
  const key = plan.path === 'split' ? plan.rays.key : plan.single.key;
  Object.assign(stats, {
    programKey, compileMs: plan.entries.reduce((sum, entry) => sum + (entry.compileMs ?? 0), 0), width, height,
    quality: scene.quality.name, cameraModel: scene.cameraModel, path: plan.path, pathReason: plan.reason, antialias: key.endsWith('+aa'), frameKind: frame.kind,
  });
}
