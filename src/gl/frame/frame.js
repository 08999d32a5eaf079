// Drawing a frame on the GL context: the full-screen triangle and the rays
// pass's points, the textures the passes read (baked disk and galaxy noise,
// the sky's stars and Milky Way, the geometry targets), the passes of a frame in order, and frames cut into
// slices that fit a time budget. The renderer (src/gl/renderer.js) owns the
// options and the programs; this owns what the passes draw with. Made again
// after a lost context.

import { setUniforms } from 'twgl.js';
import { createFullscreenTriangle } from './triangle.js';
import { createGeometryTargets, geometrySize, splitCapabilities } from './split.js';
import { createSliceScheduler } from './slices.js';
import { createFrameTarget, createRaysQuery } from './targets.js';
import { createReuse } from './reuse.js';
import { NO_TURN } from '../../physics/symmetry.js';

/**
 * Test-only: a renderer's key to what its geometry targets hold: the code word
 * of each stored ray (fate + 4 × crossings, shaders/gbuffer.glsl), or target
 * i's texels, so that a test can hold two ways of making them (the ray table,
 * the march) to the same fates and crossings. No option reaches it and no
 * declaration names it.
 */
export const STORED_RAYS = Symbol.for('interstellar-black-hole: the stored rays');

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/**
 * `stats`: the renderer's stats, whose pass counters this advances;
 * `output(width, height)`: the framebuffer a frame's picture goes to (null:
 * the canvas; a view on the page's context has its own: src/gl/surface/);
 * `flight`: the context's band in flight when views share it (slices.js);
 * `textures`: the context's baked textures (bakedTextures.js: a page's views
 * share them).
 * Returns { capabilities, prepare, drawWhole, advance, abandon, release, dispose }.
 */
export function createFrameDrawer(gl, stats, { output = () => null, flight = null, textures }) {
  const triangle = createFullscreenTriangle(gl);
  const pointsArray = gl.createVertexArray(); // no attributes: the rays pass's points come from gl_VertexID
  const capabilities = splitCapabilities(gl);
  const owner = {}; // this drawer, as the baked textures know it
  const geometryTargets = createGeometryTargets(gl);
  const frameTarget = createFrameTarget(gl); // where a sliced frame is drawn before it is shown
  const slices = createSliceScheduler(gl, flight);
  // While the rays pass's occlusion query says no pixel of the geometry at hand needs rays, it is skipped.
  const raysQuery = createRaysQuery(gl);
  const reuse = createReuse(gl); // what of the stored geometry a moved camera keeps
  let geometryKey = null; // what the geometry targets hold now
  let geometryCamera = null; // the camera they were marched for
  let geometryCount = 0; // counts the geometry passes: the rays query's answers are per marched geometry
  let skyKey = null; // what the sky target holds now: the geometry, the sky and the turn it was made for
  let pending = null; // a sliced frame under way

  /**
   * Everything a frame's passes read, fixed when it starts: { plan, uniforms,
   * geometry (its key, or null if the targets hold it), camera, kind, width,
   * height, geometryWidth, geometryHeight }. `scale`: the geometry pass's
   * internal scale (a memory budget's: the plan's programs read stored rays at
   * that scale). `geometryInputs`: what, besides the program, the size and the
   * camera, the geometry depends on (the step rule's uniforms among them); `camera` ({ position, basis, velocity }):
   * a camera that is the stored one turned about the spin axis keeps the
   * geometry, read turned (symmetry.js), its sky pass run again for each new
   * turn and kept while the turn stays; any other move of a camera whose scene
   * has a ray table takes its rays from it (reuse.js). `kind`: how the frame is made,
   * 'march' (every ray marched), 'rotated' (the stored rays turned), 'table' or 'reshade'.
   * `sky`: { sky (the scene's, resolved), stars (its list), catalog (or null) }.
   */
  function prepare(plan, uniforms, width, height, disk, geometryInputs, camera, sky, scale = 1) {
    Object.assign(uniforms, textures.sky(owner, sky.sky, sky.stars, sky.catalog));
    if (plan.bakedDisk) {
      const noise = textures.disk(owner, disk, plan.mipmappedDisk);
      uniforms.uDiskNoise = noise.texture;
      uniforms.uDiskNoiseRange = noise.range;
    }
    if (plan.bakedGalaxy) uniforms.uGalaxyDust = textures.galaxy();
    if (plan.path !== 'split') return { plan, uniforms, geometry: null, camera, kind: 'march', entries: plan.entries, width, height, geometryWidth: width, geometryHeight: height };
    const [geometryWidth, geometryHeight] = geometrySize(width, height, scale);
    if (geometryTargets.ensure(width, height, geometryWidth, geometryHeight)) geometryKey = null;
    const key = JSON.stringify([plan.geometry.header, width, height, geometryWidth, geometryHeight, ...geometryInputs]);
    const same = key === geometryKey; // the stored geometry is this size's and these options'
    const { turn, programs } = reuse.turn(same, plan, geometryCamera, camera);
    Object.assign(uniforms, geometryTargets.uniforms, {
      uGeometryTurn: [(turn ?? NO_TURN).cos, (turn ?? NO_TURN).sin],
      uGeometryScale: [geometryWidth / width, geometryHeight / height],
    });
    const geometryPixels = geometryWidth * geometryHeight;
    const costs = { march: () => slices.cost('geometry', geometryPixels), table: () => slices.cost('table', geometryPixels) };
    const table = turn === null ? reuse.table(same, plan, camera, costs) : null;
    if (table) Object.assign(uniforms, table.uniforms);
    const kind = turn === null ? (table ? 'table' : 'march') : turn.angle === 0 ? 'reshade' : 'rotated';
    const geometryPass = turn !== null ? null : table ? ['table', table.entry] : ['geometry', plan.geometry];
    const { sky: skyEntry, shade, rays } = programs;
    // The sky's light is kept while the geometry, the sky and the turn stay.
    const frameSky = JSON.stringify([key, skyEntry.header, sky.sky.starsKey, sky.sky.galaxy, sky.sky.orientation, sky.catalog !== null, (turn ?? NO_TURN).angle]);
    const entries = [...new Set([...plan.entries, skyEntry, shade, rays, ...(table ? [table.entry] : [])])];
    return { plan, uniforms, geometry: turn === null ? key : null, geometryPass, skyKey: frameSky, camera, kind, sky: skyEntry, shade, rays, entries, width, height, geometryWidth, geometryHeight };
  }

  /** The frame's passes in order: [kind, entry] ('geometry', 'sky', 'shade', 'rays'; or 'single'). */
  function framePasses(frame) {
    const { plan } = frame;
    if (plan.path === 'single') return [['single', plan.single]];
    const skipRays = !frame.geometry && raysQuery.needed(`${geometryCount}|${frame.rays.header}`) === false;
    const shading = skipRays ? [['shade', frame.shade]] : [['shade', frame.shade], ['rays', frame.rays]];
    const sky = frame.geometry || frame.skyKey !== skyKey ? [['sky', frame.sky]] : [];
    return [...(frame.geometry ? [frame.geometryPass] : []), ...sky, ...shading];
  }

  /** Whether a pass writes the geometry targets: the march's, or the ray table's (its cost learnt apart). */
  const writesGeometry = (kind) => kind === 'geometry' || kind === 'table';

  /** [width, height] of a pass: the geometry's at the internal scale, every other at the picture's. */
  const passSize = (frame, kind) => (writesGeometry(kind) ? [frame.geometryWidth, frame.geometryHeight] : [frame.width, frame.height]);

  /** Draws rows [y0, y1) (counted from the bottom) of one pass; the picture goes to `target` (null: the canvas). */
  function drawPass(frame, kind, entry, y0, y1, target) {
    const [width, height] = passSize(frame, kind);
    gl.bindFramebuffer(gl.FRAMEBUFFER, writesGeometry(kind) ? geometryTargets.framebuffer : kind === 'sky' ? geometryTargets.skyFramebuffer : target);
    gl.viewport(0, 0, width, height);
    const whole = y0 === 0 && y1 === height;
    if (!whole) {
      gl.enable(gl.SCISSOR_TEST);
      gl.scissor(0, y0, width, y1 - y0);
    }
    gl.useProgram(entry.program);
    setUniforms(entry.programInfo, frame.uniforms);
    if (kind === 'rays') {
      // One point per block of these rows; rays.vert keeps those that need rays.
      const block = capabilities.raysBlock;
      const across = Math.ceil(width / block);
      const first = Math.floor(y0 / block);
      // A whole pass over geometry not asked about yet asks whether any pixel needed rays.
      const ask = whole && raysQuery.begin(`${geometryCount}|${entry.header}`);
      gl.bindVertexArray(pointsArray);
      gl.drawArrays(gl.POINTS, first * across, (Math.ceil(y1 / block) - first) * across);
      gl.bindVertexArray(null);
      if (ask) raysQuery.end();
    } else {
      triangle.draw();
    }
    if (!whole) gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (y1 !== height) return;
    if (writesGeometry(kind)) {
      geometryKey = frame.geometry;
      geometryCamera = frame.camera;
      geometryCount += 1;
      stats.geometryPasses += 1;
      skyKey = null;
    }
    if (kind === 'sky') {
      skyKey = frame.skyKey;
      stats.skyPasses += 1;
    }
    if (kind === 'shade' || kind === 'single') stats.shadingPasses += 1;
    if (kind === 'rays') stats.raysPasses += 1;
  }

  /** A sliced frame stopped half-way leaves the geometry targets half-written. */
  function abandon() {
    if (pending?.wroteGeometry) geometryKey = null;
    if (pending?.wroteSky) skyKey = null;
    pending = null;
  }

  return {
    get capabilities() {
      return capabilities;
    },
    /** GPU memory this holds alone: the geometry and sky targets, the sliced frame's picture, the ray table (the baked textures are the context's). */
    get bytes() {
      return geometryTargets.bytes + frameTarget.bytes + reuse.bytes;
    },
    /** The stored rays' code words (STORED_RAYS), bottom row first, or, given a target's index, its RGBA texels; null when the targets hold none. */
    storedWords(target) {
      const size = geometryTargets.geometrySize;
      if (geometryKey === null || size === null) return null;
      const texels = new Float32Array(size[0] * size[1] * 4);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, geometryTargets.framebuffer);
      gl.readBuffer(gl.COLOR_ATTACHMENT0 + (target ?? 0));
      gl.readPixels(0, 0, size[0], size[1], gl.RGBA, gl.FLOAT, texels);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
      if (target !== undefined) return texels;
      return Array.from({ length: size[0] * size[1] }, (_, i) => Math.floor(texels[4 * i + 3]));
    },
    /** The targets given back (a memory budget asks): the next frame marches again. */
    release() {
      abandon();
      geometryTargets.dispose();
      frameTarget.dispose();
      reuse.dispose();
      geometryKey = null;
      skyKey = null;
    },
    prepare,
    /** Every pass of `frame`, whole, straight to the picture (a sliced frame under way is dropped). */
    drawWhole(frame) {
      const target = output(frame.width, frame.height);
      for (const [kind, entry] of framePasses(frame)) drawPass(frame, kind, entry, 0, passSize(frame, kind)[1], target);
    },
    abandon,
    /**
     * At most `budgetMs` of GPU work towards the next frame; `startFrame()`
     * gives the next frame to draw (from prepare), or null while its programs
     * compile; `version` counts the option changes. A frame whose learnt cost
     * fits is drawn whole; one that does not is drawn in bands of rows into
     * an offscreen target, one band per call and never more than one in
     * flight, and shown when its last band is done; a frame under way keeps
     * the options it started with. Returns { presented, pending, slices,
     * frameMs }: pending when there is more to draw (a frame under way, or
     * options newer than the frame just shown), work the GPU work it
     * submitted, ms (the learnt cost; the budget where nothing is learnt yet).
     */
    advance(budgetMs, version, startFrame, width, height) {
      if (slices.busy()) return { presented: false, pending: true, work: 0 };
      // A frame under way finishes with the options it started with (so that a drag still shows
      // frames on a slow GPU), unless the canvas changed size or one of its programs was evicted.
      if (pending && (pending.width !== width || pending.height !== height
        || !pending.frame.entries.every((entry) => gl.isProgram(entry.program)))) abandon();
      if (!pending) {
        const frame = startFrame();
        if (!frame) return { presented: false, pending: true, work: 0 };
        const passes = framePasses(frame);
        const pixels = (kind) => passSize(frame, kind)[0] * passSize(frame, kind)[1];
        const costs = passes.map(([kind]) => slices.cost(kind, pixels(kind)));
        if (costs.every((c) => c !== undefined) && costs.reduce((a, b) => a + b, 0) <= budgetMs) {
          const target = output(frame.width, frame.height);
          for (const [kind, entry] of passes) drawPass(frame, kind, entry, 0, passSize(frame, kind)[1], target);
          slices.submitted(passes.map(([kind]) => [kind, pixels(kind)]));
          // frameMs: the learnt cost; this frame has not been waited for.
          const cost = costs.reduce((a, b) => a + b, 0);
          return { presented: true, pending: false, slices: 1, frameMs: cost, work: cost };
        }
        pending = { frame, passes, index: 0, y: 0, lastRows: 0, count: 0, width: frame.width, height: frame.height, wroteGeometry: false, started: now(), version };
      }
      const p = pending;
      const [kind, entry] = p.passes[p.index];
      const [passWidth, passHeight] = passSize(p.frame, kind);
      const rows = slices.rows(kind, passWidth, budgetMs, passHeight - p.y, p.lastRows);
      drawPass(p.frame, kind, entry, p.y, p.y + rows, frameTarget.ensure(p.width, p.height));
      if (writesGeometry(kind)) p.wroteGeometry = true;
      if (kind === 'sky') p.wroteSky = true;
      slices.submitted([[kind, rows * passWidth]]);
      const work = slices.cost(kind, rows * passWidth) ?? budgetMs;
      p.count += 1;
      p.y += rows;
      p.lastRows = rows;
      if (p.y < passHeight) return { presented: false, pending: true, work };
      p.index += 1;
      p.y = 0;
      p.lastRows = 0;
      if (p.index < p.passes.length) return { presented: false, pending: true, work };
      // The last band is in: show the frame.
      frameTarget.show(output(p.width, p.height));
      pending = null;
      // frameMs: from its first slice to the canvas; pending when options changed while it was drawn.
      return { presented: true, pending: p.version !== version, slices: p.count, frameMs: now() - p.started, work };
    },
    dispose() {
      for (const part of [geometryTargets, slices, raysQuery, frameTarget, reuse]) part.dispose();
      textures.release(owner);
      triangle.dispose();
      gl.deleteVertexArray(pointsArray);
      pending = null;
    },
  };
}
