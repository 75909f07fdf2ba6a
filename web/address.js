// address.js: the address bar holds the piece (share.js): after every finished edit the current
// history entry is replaced, never added to, so Back leaves the page instead of undoing behind
// Undo's back (as Excalidraw and tldraw do). A link pasted into the address bar of the open page is
// opened; a damaged one stays in the address bar, with its message, so it can be seen and fixed.
import { encodeFragment } from './share.js';

const IDLE_WAIT_MS = 300;

// drawn(): resolves once the edit's paths are computed and drawn.
export function attachAddress(editor, { openFragment, describe, drawn }) {
  let writes = Promise.resolve();

  // Writes are chained, so an older, slower encoding never overwrites a newer one. They wait until
  // the edit is drawn and the page is idle (at most IDLE_WAIT_MS more): replacing the address of a
  // piece of a hundred dancers blocks the page for tens of milliseconds, which the edit's drawing
  // comes before.
  function follow() {
    const choreography = editor.choreography;
    writes = writes
      .then(drawn)
      .then(() => new Promise((resolve) => requestIdleCallback(resolve, { timeout: IDLE_WAIT_MS })))
      .then(async () => {
        const fragment = await encodeFragment(choreography);
        if (fragment !== location.hash) window.history.replaceState(null, '', fragment);
      })
      .catch((error) => editor.warn(`The link could not be updated: ${describe(error)}`));
    return writes;
  }

  editor.listen(({ committed }) => {
    if (committed) follow();
  });
  window.addEventListener('hashchange', () => openFragment(location.hash));

  return {
    follow,
    // Resolves once the address holds the piece as it stands.
    written: () => writes,
  };
}
