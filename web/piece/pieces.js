// SPDX-License-Identifier: MIT
// pieces.js: which piece is open and opening one: from the address at start (or the link the tab
// keeps, address.js), a link pasted into the address bar, a file, an example, the New dialog or the
// library of pieces kept in this browser (library.js), which every piece worked on is kept in; and
// saving it, under a file name made from its title. Untrusted text (a
// link, a file) is read by files.js and judged against the page's budget (budget.js): refused when
// too large to solve, opened only when the user confirms it when over the budget.
import { IN_THIS_TAB, keptLink } from '../io/address.js';
import { fileNameFor, readChosenFile, readPiece, saveFile, titleFromFileName } from '../io/files.js';
import { decodeFragment, hasChoreography } from '../io/share.js';
import { inWords } from '../panels/messages.js';
import { rules } from '../solver/rules.js';
import { SambaError } from '../solver/samba.js';
import { EXAMPLES, example } from './examples.js';
import { Library } from './library.js';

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

// The most recent piece of the library that can be read back, as {choreography, id}, or null.
async function lastKept(validator, library) {
  for (const entry of library.list()) {
    if (entry.damaged) continue;
    try {
      const choreography = await admit(validator, await decodeFragment(entry.link), async () => false);
      if (choreography) return { choreography: { ...choreography, title: entry.title }, id: entry.id };
    } catch {
      // A damaged entry stays listed in the library; the next one is tried.
    }
  }
  return null;
}

// The piece to show first: the one in the address (or kept in the tab for an address of
// IN_THIS_TAB, address.js), else the last piece kept in the library, else the default example.
// Returns {choreography, id, kept, problem}: id the piece's library entry (kept: whether it is
// kept there yet), problem why the address's link could not be opened. A kept link is read as
// untrusted as any other.
export async function firstPiece(validator, confirmLarge, library) {
  const last = async (why) => {
    const kept = await lastKept(validator, library);
    if (kept) return { ...kept, kept: true, problem: why && `${why} Showing your last piece, “${kept.choreography.title || 'Untitled piece'}”, kept in this browser, instead; the link stays in the address bar until your next edit.` };
    return { choreography: example(DEFAULT_EXAMPLE), id: Library.newId(), kept: false, problem: why && `${why} Showing an example instead; the link stays in the address bar until your next edit.` };
  };
  const link = location.hash === IN_THIS_TAB ? keptLink() : location.hash;
  if (link === null) return last('This address names a piece kept in the browser tab it was made in, and this tab holds none.');
  if (!hasChoreography(link)) return last('');
  try {
    const choreography = await admit(validator, await decodeFragment(link), confirmLarge);
    if (!choreography) return last('The piece in the link was not opened.');
    return { choreography, id: Library.newId(), kept: true, problem: '' };
  } catch (error) {
    return last(`This link cannot be opened: ${inWords(describe(error))}.`);
  }
}

export class Pieces {
  // first: what firstPiece gave; confirmLarge(reason) asks the user whether to open a piece over
  // the budget; library: the pieces kept in this browser (library.js).
  constructor(validator, editor, first, confirmLarge, library) {
    this.validator = validator;
    this.confirmLarge = confirmLarge;
    this.editor = editor;
    this.library = library;
    this.id = first.id;
    // Told the text of every link and file as its reading starts (main.js: the solver prepares for it).
    this.reading = () => {};
    // An example is kept once it is edited; a piece from a link, a file or New at once.
    this.keeping = first.kept;
    this.keepProblem = '';
    editor.listen(({ committed, opened }) => {
      if (committed && !opened) this.keeping = true;
    });
  }

  get fileName() {
    return fileNameFor(this.editor.choreography.title);
  }

  open(choreography, message, { id = Library.newId(), keep = true } = {}) {
    this.id = id;
    this.keeping = keep;
    this.editor.open(choreography, message);
  }

  // The piece as it stands, its link written (address.js): kept in the library when it is one to keep.
  keep(choreography, link) {
    if (!this.keeping) return;
    const problem = this.library.keep(this.id, { title: choreography.title, dancers: choreography.start.length, link });
    if (problem && problem !== this.keepProblem) this.editor.warn(`Your pieces cannot be kept in this browser: ${problem}. Save the piece as a file to keep it.`);
    this.keepProblem = problem;
  }

  async openFragment(fragment) {
    if (!hasChoreography(fragment)) return;
    try {
      const text = await decodeFragment(fragment);
      this.reading(text);
      const next = await admit(this.validator, text, this.confirmLarge);
      if (!next) {
        this.editor.say('The piece in the link was not opened: your piece is kept.');
        return;
      }
      if (JSON.stringify(next) === JSON.stringify(this.editor.choreography)) return;
      this.open(next, `Opened the piece in the link${next.title ? `, “${next.title}”` : ''}.`);
    } catch (error) {
      this.editor.warn(`This link cannot be opened: ${inWords(describe(error))}. Your piece is kept; the link stays in the address bar until your next edit.`, { untilCommit: true });
    }
  }

  async openFile(file) {
    try {
      const text = await readChosenFile(file);
      this.reading(text);
      const next = await admit(this.validator, text, this.confirmLarge);
      if (!next) {
        this.editor.say(`${file.name} was not opened: your piece is unchanged.`);
        return;
      }
      this.open(next.title ? next : { ...next, title: titleFromFileName(file.name, rules().limits.maxTitleCharacters) }, `Opened ${file.name}.`);
    } catch (error) {
      this.editor.warn(`This file cannot be opened: ${inWords(describe(error))}. Your piece is unchanged.`);
    }
  }

  openExample(id) {
    this.open(example(id), `Opened the example “${exampleNamed(id).title}”.`, { keep: false });
  }

  openNew(choreography, description) {
    this.open(choreography, `New piece: ${description}. Undo brings back the piece before.`);
  }

  // Opens the library's entry `id`; false (with a message) when it cannot be read.
  async openKept(id) {
    const entry = this.library.get(id);
    if (!entry || entry.damaged) return false;
    try {
      const next = await admit(this.validator, await decodeFragment(entry.link), this.confirmLarge);
      if (!next) return true;
      this.open({ ...next, title: entry.title }, `Opened “${entry.title || 'Untitled piece'}”, kept in this browser.`, { id });
      return true;
    } catch (error) {
      this.editor.warn(`This kept piece cannot be opened: ${inWords(describe(error))}. The others are unchanged.`);
      return false;
    }
  }

  save() {
    const name = this.fileName;
    saveFile(this.editor.choreography, name);
    this.editor.say(`Saved the piece as “${name}” (in your downloads).`);
  }
}
