// SPDX-License-Identifier: MIT
// files.js: saving the choreography as a JSON file download, opening one with the file picker, and
// reading untrusted text (a file, a link) into a choreography.
import { judgeCost } from '../panels/budget.js';
import { withDefaults } from '../piece/state.js';
import { MAX_TEXT_BYTES, SambaError } from '../solver/samba.js';

export const FILE_SUFFIX = '.samba.json';

// What a piece's files are called: its title's letters and digits, words joined by hyphens ("piece"
// for an untitled one), without a suffix.
export function baseNameFor(title) {
  const words = title.normalize('NFKD').replace(/\p{M}/gu, '').replace(/[^\p{L}\p{N}]+/gu, ' ').trim().toLowerCase().split(' ').filter(Boolean);
  return words.join('-').slice(0, 60) || 'piece';
}

export const fileNameFor = (title) => baseNameFor(title) + FILE_SUFFIX;

// The title a piece opened from a file without one takes: the file's name without its suffix, its
// control characters (a name may hold them) made spaces, at most `most` characters.
export const titleFromFileName = (name, most) =>
  Array.from(name.replace(/(\.samba)?\.json$/iu, '').replace(/[\u0000-\u001f\u007f-\u009f]/gu, ' '))
    .slice(0, most)
    .join('');

export function saveFile(choreography, filename) {
  downloadBlob(new Blob([JSON.stringify(choreography, null, 2) + '\n'], { type: 'application/json' }), filename);
}

// Hands a blob to the browser as a download called `filename`. The browser reads the object URL
// after the click's task, at its own pace (a large picture under load takes a while): revoked at
// once, the download can come out cut short, so the URL is kept for a minute.
export function downloadBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = filename;
  link.click();
  setTimeout(() => URL.revokeObjectURL(url), 60000);
}

// The text of a file the user picked, refused when it is too large to be a choreography or is not
// text (UTF-8) at all: a picture or a zip opened by mistake is said to be one, not "too large" (its
// bytes, read as text with replacement characters, would grow past the limit).
export async function readChosenFile(file) {
  if (file.size > MAX_TEXT_BYTES) throw new SambaError(`the file is larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`);
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(await file.arrayBuffer());
  } catch {
    throw new SambaError('the file is not text, so it is not a SAMBA piece (a piece is a .samba.json file)');
  }
}

// The piece in untrusted text, checked by the core's validator, and what solving it takes (budget.js).
// validator: something with validate(text) resolving to samba.js's answer (validator-client.js).
// Resolves to {choreography, judged}; rejects with a SambaError saying what is wrong.
export async function readPiece(validator, text) {
  const { choreography: read, cost } = await validator.validate(text);
  const choreography = withDefaults(read);
  return { choreography, judged: judgeCost(cost, choreography.start.length) };
}
