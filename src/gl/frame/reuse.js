// What a split frame keeps of the stored geometry when the camera has moved
// (frame.js asks): a camera that is the stored one turned about the spin axis
// reads the stored rays turned (src/physics/symmetry.js); any other move of a
// camera by a hole at rest takes its rays from its radius's ray table
// (src/physics/rayTable.js); anything else marches.

import { axialTurn } from '../../physics/symmetry.js';
import { length } from '../../physics/vec3.js';
import { tableServes } from '../../physics/rayTable.js';
import { createRayTableTexture } from './rayTableTexture.js';

/** Whether a turned camera's programs have compiled; one that failed is an error like any program's. */
function turnedReady(turned) {
  const entries = [turned.sky, turned.shade, turned.rays];
  if (!entries.every((entry) => entry.poll())) return false;
  for (const entry of entries) if (entry.error) throw entry.error;
  return true;
}

/**
 * Whether a camera at a new radius takes the table, which must first be built
 * on the CPU: where the march's learnt cost is known (a renderer drawing with
 * advance() learns each pass's), only if building and reading the table costs
 * less than marching (on a fast GPU a march can cost less than the build, and
 * a zoom or a fall, a new radius every frame, then marches); unknown, it does.
 */
export function buildPays({ buildMs, tableMs, marchMs }) {
  if (marchMs === undefined || buildMs === null) return true;
  return buildMs + (tableMs ?? 0) < marchMs;
}

/**
 * { turn(), table(), bytes, dispose() }; `same`: the stored geometry is the
 * frame's size's and options'; `costs`: { march(), table() }, the learnt ms of
 * the frame's geometry pass each way (undefined before any is learnt).
 */
export function createReuse(gl) {
  const rayTable = createRayTableTexture(gl);
  return {
    /**
     * The turn that takes `stored`, the camera the geometry was made for, to
     * `camera` (NO_TURN's angle, 0, for the same camera), or null: make the
     * rays again. A turn needs its three programs, compiled the first time
     * (till then, marched); a turned camera at rest keeps its turned rays, the
     * sky's light behind them kept in the sky's target like any other frame's.
     * `programs`: the sky, shade and rays programs the frame draws with.
     */
    turn(same, plan, stored, camera) {
      const turn = same ? axialTurn(stored, camera) : null;
      if (turn === null || turn.angle === 0) return { turn, programs: plan };
      const turned = plan.turned?.();
      if (!turned || !turnedReady(turned)) return { turn: null, programs: plan };
      return { turn, programs: turned };
    },
    /**
     * The ray table's geometry pass and its uniforms ({ entry, uniforms }),
     * or null: march. Its program starts compiling the first time a camera
     * moves from the stored one; from then on, once compiled, it makes every
     * geometry pass of a camera it serves (a resize's too). The table is built
     * for each new radius, where that pays (buildPays).
     */
    table(same, plan, camera, costs) {
      const r0 = length(camera.position);
      if (!plan.table || !tableServes(r0)) return null;
      const entry = plan.table(same);
      if (!entry || !entry.poll()) return null;
      if (entry.error) throw entry.error;
      if (!rayTable.holds(r0, plan.tableRule) && !buildPays({ buildMs: rayTable.buildMs, tableMs: costs.table(), marchMs: costs.march() })) return null;
      return { entry, uniforms: rayTable.uniforms(r0, plan.tableRule) };
    },
    /** GPU memory the table holds. */
    get bytes() {
      return rayTable.bytes;
    },
    dispose() {
      rayTable.dispose();
    },
  };
}
