// A scene's plan: the programs a frame of it draws with, in the split frame's
// four passes (and a turned camera's three, compiled the first time a camera
// turns, and the ray table's geometry pass, the first time it moves otherwise:
// frame/frame.js asks) or in one pass, and which baked textures they
// read. Stored rays at a reduced internal scale are read by programs of their own.

import { singlePassReason, splitDefines } from '../frame/split.js';
import { sceneDefines } from './defines.js';
import { raysVertexSource } from './shaderSource.js';

/**
 * { path, reason, entries, scaled, geometry?, sky?, shade?, rays?, turned?(), table?() (or null), single?,
 * evicted(), bakedDisk, bakedGalaxy } for `scene` on a context offering `capabilities`
 * (split.js); `entryFor(defines, vertex?)` gives the cached program entry. `scaled`:
 * the geometry targets are at a reduced internal scale (a memory budget), and the
 * sky, shade and rays programs read them so.
 */
export function planScene(scene, capabilities, entryFor, scaled = false) {
  const reason = singlePassReason(scene, capabilities);
  let plan;
  if (reason === null) {
    const defines = splitDefines(scene, capabilities.raysBlock);
    const shading = (d) => ({ sky: entryFor(d.sky), shade: entryFor(d.shade), rays: entryFor(d.rays, raysVertexSource(d.rays.header)) });
    const geometry = entryFor(defines.geometry);
    const { sky, shade, rays } = shading(scaled ? defines.variant({ scaled }) : defines);
    plan = { path: 'split', reason, scaled, geometry, sky, shade, rays, entries: [geometry, sky, shade, rays] };
    let turned = null;
    plan.turned = () => {
      if (!turned || [turned.sky, turned.shade, turned.rays].some((entry) => entry.evicted)) turned = shading(defines.variant({ turned: true, scaled }));
      return turned;
    };
    // The geometry pass that reads the camera radius's ray table: plan.table(true) starts compiling it
    // (the first time a camera moves), plan.table(false) gives it only if started.
    let table = null;
    plan.tableRule = scene.quality;
    plan.table = defines.table && ((start) => {
      if (!table && !start) return null;
      if (!table || table.evicted) table = entryFor(defines.table);
      return table;
    });
  } else {
    const single = entryFor(sceneDefines(scene, capabilities.floatTargets));
    plan = { path: 'single', reason, scaled: false, single, entries: [single] };
  }
  // A program the cache deleted (program.js) cannot be drawn with: the renderer plans again.
  plan.evicted = () => plan.entries.some((entry) => entry.evicted);
  // Which baked textures the plan's programs read, said once rather than looked up every frame.
  plan.bakedDisk = (plan.shade ?? plan.single).header.includes('#define DISK_TEXTURE_BAKED');
  plan.mipmappedDisk = plan.bakedDisk && (plan.shade ?? plan.single).header.includes('#define DISK_TEXTURE_MIPMAPPED');
  plan.bakedGalaxy = plan.entries.some((entry) => entry.header.includes('#define GALAXY_TEXTURE_BAKED'));
  return plan;
}
