// SPDX-License-Identifier: MIT
// address.js: the address bar holds the piece (share.js): after every finished edit the current
// history entry is replaced, never added to, so Back leaves the page instead of undoing behind
// Undo's back (as Excalidraw and tldraw do). A link pasted into the address bar of the open page is
// opened; a damaged one stays in the address bar, with its message, so it can be seen and fixed.
//
// A long link (a large piece) is not written into the address bar after every edit: the address
// then reads IN_THIS_TAB and the link is kept in the tab's session storage, which a reload of the
// tab reads back (keptLink, pieces.js); Copy link writes the whole link (share()). Replacing the
// address makes the browser look over the page's form fields, so its cost grows with the roster
// (a piece with a long link has many dancers): in the 1000-drone example, 7 to 30 ms for a 1 KB
// link and 40 to 170 ms for its own 25.6 KB one, against 1 to 2 ms in the 20-dancer example
// (Chromium, seven calls each, on a busy 2-core machine): a pause after each edit of a drag. Every
// example but the drone show has a link under 600 characters.
import { whenIdle } from '../panels/page-writes.js';
import { SambaError } from '../solver/samba.js';

// The fragments of pieces made in a worker of their own (link-worker.js).
class LinkEncoder {
  constructor() {
    this.worker = new Worker(new URL('./link-worker.js', import.meta.url), { type: 'module' });
    this.pending = new Map(); // id: {resolve, reject}
    this.nextId = 1;
    this.worker.onmessage = ({ data: { id, fragment, message } }) => {
      const request = this.pending.get(id);
      this.pending.delete(id);
      if (message === undefined) request.resolve(fragment);
      else request.reject(new SambaError(`the link could not be compressed (${message})`));
    };
    this.worker.onerror = (event) => {
      event.preventDefault?.();
      const failed = [...this.pending.values()];
      this.pending.clear();
      failed.forEach(({ reject }) => reject(new SambaError(`the link's worker stopped with an error (${event.message || 'no message'})`)));
    };
  }

  // The fragment of the choreography's link (share.js encodeFragment's).
  encode(choreography) {
    const id = this.nextId++;
    const text = JSON.stringify(choreography);
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, text });
    });
  }
}

const IDLE_WAIT_MS = 300;
export const LONG_LINK_CHARS = 4096;
export const IN_THIS_TAB = '#in-this-tab';
const KEPT = 'samba-studio-link';

// The link kept for an address of IN_THIS_TAB, or null (none kept, or no session storage).
export function keptLink() {
  try {
    return sessionStorage.getItem(KEPT);
  } catch {
    return null;
  }
}

// Keeps a link in the tab's session storage; false when it cannot (none, or over its quota).
function keep(fragment) {
  try {
    sessionStorage.setItem(KEPT, fragment);
    return true;
  } catch {
    return false;
  }
}

function forget() {
  try {
    sessionStorage.removeItem(KEPT);
  } catch {
    // No session storage: nothing was kept.
  }
}

function show(fragment) {
  if (fragment !== location.hash) window.history.replaceState(null, '', fragment);
}

// drawn(): resolves once the edit's paths are computed and drawn; written(choreography, link): told
// each link written, for the piece it holds (the library keeps it, pieces.js).
export function attachAddress(editor, { openFragment, describe, drawn, written }) {
  let writes = Promise.resolve();
  const links = new LinkEncoder();

  // Writes are chained, so an older, slower encoding never overwrites a newer one. They wait until
  // the edit is drawn and the page is idle (at most IDLE_WAIT_MS more): replacing the address of a
  // piece of a hundred dancers blocks the page for tens of milliseconds, which the edit's drawing
  // comes before.
  function follow() {
    const choreography = editor.choreography;
    writes = writes
      .then(drawn)
      .then(() => whenIdle(IDLE_WAIT_MS))
      .then(async () => {
        const fragment = await links.encode(choreography);
        written(choreography, fragment);
        if (fragment.length > LONG_LINK_CHARS && keep(fragment)) {
          show(IN_THIS_TAB);
        } else {
          forget();
          show(fragment);
        }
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
    // Resolves once the address holds the piece as it stands (or IN_THIS_TAB, for a long link).
    written: () => writes,
    // Writes the whole link of the piece as it stands into the address bar, however long, and
    // resolves to it: what Copy link copies.
    share() {
      const choreography = editor.choreography;
      const link = writes.then(async () => {
        show(await links.encode(choreography));
        forget();
        return location.href;
      });
      writes = link.catch(() => {}); // the caller is told; later writes go on
      return link;
    },
  };
}
