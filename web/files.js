// files.js: saving the choreography as a JSON file download and opening one with the file picker.
import { MAX_TEXT_BYTES, SambaError } from './samba.js';

export function saveFile(choreography, filename = 'choreography.samba.json') {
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
