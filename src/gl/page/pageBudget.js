// The page's memory budget (memoryBudget.js), shared by every view on its
// context: set by configure({ memoryBudget }) or, where the page has not
// called it, by the first view that gives a memory-budget attribute; else
// DEFAULT_MEMORY_BUDGET. It may be lowered or raised at any time: each view
// takes the new budget at its next frame.

import { DEFAULT_MEMORY_BUDGET, checkMemoryBudget, createMemoryBudget } from './memoryBudget.js';

let chosen = null; // MiB: configure()'s, else the first view's attribute; null until either
let budget = null;

const choose = (mib) => {
  chosen = mib;
  if (budget) budget.mib = mib;
};

/** Page-wide settings: { memoryBudget } in MiB. Returns the settings in force. */
export function configure(settings = {}) {
  if (settings === null || typeof settings !== 'object' || Array.isArray(settings)) throw new TypeError(`configure: expected an object, got ${JSON.stringify(settings)}`);
  for (const key of Object.keys(settings)) if (key !== 'memoryBudget') throw new RangeError(`configure: unknown setting "${key}"; expected 'memoryBudget'`);
  if (settings.memoryBudget !== undefined) choose(checkMemoryBudget(settings.memoryBudget, 'configure: memoryBudget'));
  return { memoryBudget: chosen ?? DEFAULT_MEMORY_BUDGET };
}

/** A view's memory-budget attribute (MiB, or null): the page's budget if neither configure() nor an earlier view set one. */
export function offerMemoryBudget(mib) {
  if (mib === null || mib === undefined || chosen !== null) return;
  choose(checkMemoryBudget(mib, '<black-hole-view memory-budget>'));
}

/** The page's budget, made with the page's context; `shared()`: the bytes of the context's shared textures. */
export function pageBudget(shared) {
  budget ??= createMemoryBudget(chosen ?? DEFAULT_MEMORY_BUDGET, shared);
  return budget;
}

/** What the page's views hold on the GPU now: { budget (MiB), bytes (in all), shared (of them, the textures every view shares) }. */
export function memoryUsage() {
  return { budget: budget?.mib ?? chosen ?? DEFAULT_MEMORY_BUDGET, bytes: budget?.bytes ?? 0, shared: budget?.shared ?? 0 };
}
