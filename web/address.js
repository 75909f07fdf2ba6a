// address.js: the address bar holds the piece (share.js): after every finished edit the current
// history entry is replaced, never added to, so Back leaves the page instead of undoing behind
// Undo's back (as Excalidraw and tldraw do). A link pasted into the address bar of the open page is
// opened; a damaged one stays in the address bar, with its message, so it can be seen and fixed.
import { encodeFragment } from './share.js';

export function attachAddress(editor, { openFragment, describe }) {
  let writes = Promise.resolve();

  // Writes are chained, so an older, slower encoding never overwrites a newer one.
  function follow() {
    const choreography = editor.choreography;
    writes = writes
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
