// A view's part in a lost context (the page's, every view's: src/gl/page/):
// it says so in its message and an event, and after the restore, once its
// renderer has rebuilt itself, draws again without the host doing anything.

const LOST_MESSAGE = 'The GPU context was lost; this view draws again when the browser restores it.';

/** Listens on `view.canvas` until `signal` aborts. */
export function listenForContext(view, signal) {
  view.canvas.addEventListener('webglcontextlost', () => {
    view.messageBox.textContent = LOST_MESSAGE;
    view.dispatchEvent(new CustomEvent('black-hole-context-lost'));
  }, { signal });
  // The renderer rebuilds itself on the same event: the view goes on a task later, once its listener has run.
  view.canvas.addEventListener('webglcontextrestored', () => {
    setTimeout(() => view.renderer?.ready.then(() => {
      if (view.dataset.state !== 'error') view.messageBox.textContent = '';
      view.dispatchEvent(new CustomEvent('black-hole-context-restored'));
      view.schedule();
    }, (error) => view.fail(error)));
  }, { signal });
}
