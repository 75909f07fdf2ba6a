// files.js: saving the choreography as a JSON file download, opening one with the file picker, and
// reading untrusted text (a file, a link) into a choreography.
import { rosterProblem } from './dancers.js';
import { MAX_TEXT_BYTES, SambaError } from './samba.js';
import { withDefaults } from './state.js';

export const FILE_SUFFIX = '.samba.json';

// A file name for a piece called `title`: its letters and digits, words joined by hyphens.
export function fileNameFor(title) {
  if (title.toLowerCase().endsWith('.json')) return title;
  const words = title.normalize('NFKD').replace(/\p{M}/gu, '').replace(/[^\p{L}\p{N}]+/gu, ' ').trim().toLowerCase().split(' ').filter(Boolean);
  return (words.join('-').slice(0, 60) || 'piece') + FILE_SUFFIX;
}

export function saveFile(choreography, filename) {
  const blob = new Blob([JSON.stringify(choreography, null, 2) + '\n'], { type: 'application/json' });
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = filename;
  link.click();
  // The download has started from the click; the object URL is no longer needed after this task.
  setTimeout(() => URL.revokeObjectURL(url), 0);
}

// The text of a file the user picked, refused when it is too large to be a choreography.
export async function readChosenFile(file) {
  if (file.size > MAX_TEXT_BYTES) throw new SambaError(`the file is larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`);
  return file.text();
}

// The choreography in untrusted text, checked by the core's validator and against the roster's rules
// (names of at most 100 characters, no control characters); throws SambaError saying what is wrong.
// The core's reader fills in a stage, timing and limits for a file without them; a piece opens
// without what its file did not have, as it was written (the core fills them in again each time).
export function readChoreography(validator, text) {
  const normalized = validator.validate(text).choreography;
  const given = JSON.parse(text);
  for (const field of ['stage', 'timing', 'limits']) if (!(field in given)) delete normalized[field];
  const choreography = withDefaults(normalized);
  const problem = rosterProblem(choreography);
  if (problem) throw new SambaError(problem);
  return choreography;
}
