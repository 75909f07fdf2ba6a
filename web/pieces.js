// pieces.js: which piece is open and what it is called, and opening one: from the address at
// start (or the link the tab keeps, address.js), a link pasted into the address bar, a file, an
// example or the New dialog; and saving it, under a file name made from its name. Untrusted text (a
// link, a file) is read by files.js and judged against the page's budget (budget.js): refused when
// too large to solve, opened only when the user confirms it when over the budget.
import { IN_THIS_TAB, keptLink } from './address.js';
import { EXAMPLES, example } from './examples.js';
import { fileNameFor, readChosenFile, readPiece, saveFile } from './files.js';
import { SambaError } from './samba.js';
import { decodeFragment, hasChoreography } from './share.js';

const DEFAULT_EXAMPLE = 'figure-4';

export function describe(error) {
  return error instanceof SambaError ? error.message : `unexpected failure (${error?.message ?? error})`;
}

// The piece in untrusted text, or null when it is over the budget and the user would not open it;
// throws SambaError saying what is wrong. confirmLarge(reason) resolves to the user's answer.
async function admit(validator, text, confirmLarge) {
  const { choreography, judged } = await readPiece(validator, text);
  if (judged.verdict === 'refuse') throw new SambaError(`it is too large to compute here: ${judged.reason}`);
  if (judged.verdict === 'confirm' && !(await confirmLarge(judged.reason))) return null;
  return choreography;
}

const exampleNamed = (id) => EXAMPLES.find((entry) => entry.id === id) ?? EXAMPLES[0];
const exampleTitle = (id) => `Example: ${exampleNamed(id).title}`;

// The piece to show first: the one in the address (or kept in the tab for an address of
// IN_THIS_TAB, address.js), else the default example. Returns {choreography, title, fileName,
// problem} (problem: why the address's link could not be opened). A kept link is read as
// untrusted as any other.
export async function firstPiece(validator, confirmLarge) {
  const fallback = { choreography: example(DEFAULT_EXAMPLE), title: exampleTitle(DEFAULT_EXAMPLE), fileName: `${DEFAULT_EXAMPLE}.samba.json`, problem: '' };
  const link = location.hash === IN_THIS_TAB ? keptLink() : location.hash;
  if (link === null) return { ...fallback, problem: 'This address names a piece kept in the browser tab it was made in, and this tab holds none: showing an example instead. Copy link gives a link that holds the whole piece.' };
  if (!hasChoreography(link)) return fallback;
  try {
    const choreography = await admit(validator, await decodeFragment(link), confirmLarge);
    if (!choreography) return { ...fallback, problem: 'The piece in the link was not opened. Showing an example instead; the link stays in the address bar until your next edit.' };
    return { choreography, title: 'Shared piece', fileName: fileNameFor('shared piece'), problem: '' };
  } catch (error) {
    return { ...fallback, problem: `This link cannot be opened: ${describe(error)}. Showing an example instead; the link stays in the address bar until your next edit.` };
  }
}

export class Pieces {
  // first: what firstPiece gave; titleElement shows the piece's name; confirmLarge(reason) asks
  // the user whether to open a piece over the budget.
  constructor(validator, editor, titleElement, first, confirmLarge) {
    this.validator = validator;
    this.confirmLarge = confirmLarge;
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
      const next = await admit(this.validator, await decodeFragment(fragment), this.confirmLarge);
      if (!next) {
        this.editor.say('The piece in the link was not opened: your piece is kept.');
        return;
      }
      if (JSON.stringify(next) === JSON.stringify(this.editor.choreography)) return;
      this.open(next, 'Opened the piece in the link.', 'Shared piece');
    } catch (error) {
      this.editor.warn(`This link cannot be opened: ${describe(error)}. Your piece is kept; the link stays in the address bar until your next edit.`, { untilCommit: true });
    }
  }

  async openFile(file) {
    try {
      const next = await admit(this.validator, await readChosenFile(file), this.confirmLarge);
      if (!next) {
        this.editor.say(`${file.name} was not opened: your piece is unchanged.`);
        return;
      }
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
