// pieces.js: which piece is open and what it is called, and opening one: from the address at
// start, a link pasted into the address bar, a file, an example or the New dialog; and saving it,
// under a file name made from its name. Untrusted text (a link, a file) is read by files.js.
import { EXAMPLES, example } from './examples.js';
import { fileNameFor, readChoreography, readChosenFile, saveFile } from './files.js';
import { SambaError } from './samba.js';
import { decodeFragment, hasChoreography } from './share.js';

const DEFAULT_EXAMPLE = 'figure-4';

export function describe(error) {
  return error instanceof SambaError ? error.message : `unexpected failure (${error?.message ?? error})`;
}

const exampleNamed = (id) => EXAMPLES.find((entry) => entry.id === id) ?? EXAMPLES[0];
const exampleTitle = (id) => `Example: ${exampleNamed(id).title}`;

// The piece to show first: the one in the address, else the default example. Returns
// {choreography, title, fileName, problem} (problem: why the address's link could not be opened).
export async function firstPiece(validator) {
  const fallback = { choreography: example(DEFAULT_EXAMPLE), title: exampleTitle(DEFAULT_EXAMPLE), fileName: `${DEFAULT_EXAMPLE}.samba.json`, problem: '' };
  if (!hasChoreography(location.hash)) return fallback;
  try {
    return { choreography: readChoreography(validator, await decodeFragment(location.hash)), title: 'Shared piece', fileName: fileNameFor('shared piece'), problem: '' };
  } catch (error) {
    return { ...fallback, problem: `This link cannot be opened: ${describe(error)}. Showing an example instead; the link stays in the address bar until your next edit.` };
  }
}

export class Pieces {
  // first: what firstPiece gave; titleElement shows the piece's name.
  constructor(validator, editor, titleElement, first) {
    this.validator = validator;
    this.editor = editor;
    this.titleElement = titleElement;
    this.show(first.title, first.fileName);
  }

  show(title, fileName = fileNameFor(title)) {
    this.title = title;
    this.fileName = fileName;
    this.titleElement.textContent = title;
  }

  open(choreography, message, title, fileName) {
    this.editor.open(choreography, message);
    this.show(title, fileName);
  }

  async openFragment(fragment) {
    if (!hasChoreography(fragment)) return;
    try {
      const next = readChoreography(this.validator, await decodeFragment(fragment));
      if (JSON.stringify(next) === JSON.stringify(this.editor.choreography)) return;
      this.open(next, 'Opened the piece in the link.', 'Shared piece');
    } catch (error) {
      this.editor.warn(`This link cannot be opened: ${describe(error)}. Your piece is kept; the link stays in the address bar until your next edit.`, { untilCommit: true });
    }
  }

  async openFile(file) {
    try {
      const next = readChoreography(this.validator, await readChosenFile(file));
      this.open(next, `Opened ${file.name}.`, file.name, file.name);
    } catch (error) {
      this.editor.warn(`This file cannot be opened: ${describe(error)}. Your piece is unchanged.`);
    }
  }

  openExample(id) {
    this.open(example(id), `Opened the example “${exampleNamed(id).title}”.`, exampleTitle(id), `${id}.samba.json`);
  }

  openNew(choreography, description) {
    this.open(choreography, `New piece: ${description}. Undo brings back the piece before.`, 'New piece');
  }

  save() {
    saveFile(this.editor.choreography, this.fileName);
    this.editor.say(`Saved the piece as “${this.fileName}” (in your downloads).`);
  }
}
