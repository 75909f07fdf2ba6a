// SPDX-License-Identifier: MIT
// link-worker.js: a piece's JSON text made into the fragment of its link (share.js) away from the
// page's thread: compressing the text of a thousand dancers took the page's thread up to 45 ms on a
// busy machine, in the middle of whatever it did next. Receives {id, text}; answers {id, fragment}
// or {id, message} when the text cannot be compressed.
import { encodeText } from './share.js';

self.onmessage = async ({ data: { id, text } }) => {
  try {
    self.postMessage({ id, fragment: await encodeText(text) });
  } catch (error) {
    self.postMessage({ id, message: `${error?.message ?? error}` });
  }
};
