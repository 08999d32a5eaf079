// The page's views share one frame budget: one animation-frame loop serves
// every view with something to draw, in turn (round-robin), until the GPU
// work submitted in that animation frame reaches the budget. Each view's own
// requestAnimationFrame would give each its whole budget, and a page of many
// views would submit many budgets a frame (all on one context, one GPU).
//
// A view is { step() → ms of GPU work it submitted, budget() → its frame budget, ms }.

let queue = []; // views waiting, the ones left over from the last turn first
let frame = 0; // the animation frame asked for; -1 during a tick (the tick asks for the next itself)

function tick() {
  frame = -1;
  const turn = queue;
  queue = [];
  let spent = 0;
  let served = 0;
  const budget = Math.max(0, ...turn.map((view) => view.budget()));
  while (turn.length && (served === 0 || spent < budget)) {
    const view = turn.shift();
    served += 1;
    spent += view.step() ?? 0;
  }
  // Those not served this time go first next time; a view that asked again while served, after them.
  queue = [...turn, ...queue.filter((view) => !turn.includes(view))];
  frame = queue.length ? requestAnimationFrame(tick) : 0;
}

/** `view` draws in the next animation frame its turn comes in (asking twice is asking once). */
export function requestViewFrame(view) {
  if (!queue.includes(view)) queue.push(view);
  if (!frame) frame = requestAnimationFrame(tick);
}

/** `view` no longer wants a frame (it left the page). */
export function cancelViewFrame(view) {
  queue = queue.filter((other) => other !== view);
}
