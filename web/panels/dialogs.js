// SPDX-License-Identifier: MIT
// dialogs.js: the page's dialogs (native <dialog>: Escape closes them, the focus returns where it
// was): a new piece on the stage in use, the question before removing dancers while a key formation is edited, the
// question before opening a large piece, and the list of keyboard shortcuts.
import { ARRANGEMENTS, newPiece } from '../piece/arrange.js';
import { dancersPhrase } from '../piece/dancers.js';
import { formationName } from '../piece/editor.js';
import { presetOf } from '../piece/stage-units.js';
import { rules } from '../solver/rules.js';
import { composing } from './keyboard.js';

// Calls act() when the dialog's form is submitted by the button of value `value`: on the
// submission itself, within the click's handling, not on the dialog's close event, which the
// browser fires a task later (a wait for the page to settle begun between the two missed the
// change: the browser tests of New and of Delete failed so, now and then).
function onSubmitBy(dialog, value, act) {
  dialog.querySelector('form').addEventListener('submit', (event) => {
    if (event.submitter?.value === value) act();
  });
}

// The New dialog: a title, how many dancers, how they stand at the start and at the end, on the
// stage in use (floor()), with the piece's timing and limits. What it will make is said below the
// fields as they change (how far apart, or why it does not fit the stage: then Create says so and
// makes nothing). Each dancer gets the end place of least travel (the core's assignment, through
// `reader`, as Assign end places does). `created(piece, description)` receives the new
// choreography. Enter in a field creates (the form's first button, the one an implicit submission
// would press, is Cancel). Returns {settled}: resolves once the last piece asked for is made.
// titleProblem(title): what the core says of a title, "" when it takes it.
export function attachNewDialog(elements, editor, floor, reader, titleProblem, created) {
  const { newDialog: dialog, newTitle: title, newCount: count, newStart: start, newEnd: end, new: open, newCreate: create, newFit: fit } = elements;
  for (const select of [start, end]) for (const kind of ARRANGEMENTS) select.add(new Option(kind, kind));
  start.value = 'line';
  end.value = 'circle';
  count.max = String(rules().limits.maxDancers);
  let done = Promise.resolve();

  // The piece the fields ask for, as newPiece makes it, or {problem}.
  function asked() {
    const dancers = Math.round(Number(count.value));
    if (!(dancers >= 1 && dancers <= rules().limits.maxDancers)) return { dancers, problem: `give 1 to ${rules().limits.maxDancers.toLocaleString('en')} dancers` };
    const titled = title.value.trim();
    const problem = titleProblem(titled);
    if (problem) return { dancers, problem, about: 'title' };
    const { choreography } = editor;
    const made = newPiece({ count: dancers, start: start.value, end: end.value, title: titled, stage: floor(), timing: choreography.timing, limits: editor.limits });
    return { dancers, ...made };
  }

  function describeFit() {
    const stage = floor();
    const made = asked();
    fit.textContent = made.problem
      ? made.about === 'title'
        ? `That title cannot be used: it ${made.problem}.`
        : `This does not fit: ${made.problem}.`
      : `On ${presetLabel(stage)}: neighbours ${Number((made.spacing / stage.scale).toPrecision(3))} ${stage.unit} apart.`;
    return made;
  }
  // No maxLength: a title pasted too long stays whole in the field, refused with the core's words.
  for (const field of [title, count, start, end]) field.addEventListener('input', describeFit);

  open.addEventListener('click', () => {
    dialog.returnValue = '';
    title.value = '';
    describeFit();
    dialog.showModal();
    count.select();
  });
  dialog.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter' || composing(event) || event.shiftKey || event.ctrlKey || event.altKey || event.metaKey) return;
    if (event.target instanceof HTMLButtonElement) return;
    event.preventDefault();
    create.form.requestSubmit(create);
  });
  dialog.querySelector('form').addEventListener('submit', (event) => {
    if (event.submitter?.value !== 'create') return;
    const made = describeFit();
    if (made.problem) {
      // The dialog stays open, saying why.
      event.preventDefault();
      (made.about === 'title' ? title : count).focus();
      return;
    }
    const description = `${made.dancers} ${made.dancers === 1 ? 'dancer' : 'dancers'} from a ${start.value} to a ${end.value} on ${presetLabel(floor())}, ${Number((made.spacing / floor().scale).toPrecision(3))} ${floor().unit} apart`;
    done = reader.assign(made.choreography, []).then(
      ({ choreography: assigned }) => created({ ...made.choreography, end: assigned.end }, `${description}, each given the end place of least travel`),
      () => created(made.choreography, description),
    );
  });
  return { settled: () => done };
}

// "the dance stage, 12 × 8 m" or "this piece's stage, 16 × 10 m".
function presetLabel(stage) {
  const preset = presetOf(stage);
  return preset ? `the ${preset.label.replace(/^./u, (c) => c.toLowerCase())}` : `this piece’s stage, ${stage.width} × ${stage.depth} ${stage.unit}`;
}

// Deletes the selection, asking first when a key formation is being edited; the focus then goes
// to the stage (the button that was pressed may be disabled now). Returns the function that does it.
export function attachDeleteConfirmation(elements, editor) {
  const { confirmDialog: dialog, confirmText: text, stage } = elements;
  onSubmitBy(dialog, 'remove', () => editor.deleteSelection({ confirmed: true }));
  dialog.addEventListener('close', () => stage.focus());
  return function deleteSelected() {
    const outcome = editor.deleteSelection();
    if (outcome === 'confirm') {
      const { choreography, selection, formation } = editor;
      text.textContent = `Delete removes ${dancersPhrase(choreography, selection)} from every formation of the piece, not only from ${formationName(choreography, formation)}. A dancer is in every formation: to change where one stands here, drag it.`;
      dialog.returnValue = '';
      dialog.showModal();
      return;
    }
    if (document.activeElement?.disabled || document.activeElement === document.body) stage.focus();
  };
}

// The question before opening a piece over the page's budget (budget.js). Returns confirm(reason),
// which resolves to whether the user chose to open it.
export function attachCostDialog(elements) {
  const { costDialog: dialog, costText: text } = elements;
  return (reason) =>
    new Promise((resolve) => {
      text.textContent = `This piece is large: ${reason}. While it is computed the page stays usable, shows the progress and can stop it.`;
      dialog.returnValue = '';
      // Answered on the submission where a button answers (as onSubmitBy), on the close event where
      // Escape does; whichever comes first removes both listeners.
      const listening = new AbortController();
      const answer = (open) => {
        listening.abort();
        resolve(open);
      };
      dialog.querySelector('form').addEventListener('submit', (event) => answer(event.submitter?.value === 'open'), { signal: listening.signal });
      dialog.addEventListener('close', () => answer(dialog.returnValue === 'open'), { signal: listening.signal });
      dialog.showModal();
    });
}

export function attachKeysDialog(elements, shortcuts) {
  const { keysDialog: dialog, keysTable: table, keys: button } = elements;
  table.tBodies[0].replaceChildren(
    ...shortcuts.map(([keys, what]) => {
      const row = document.createElement('tr');
      const key = document.createElement('td');
      key.textContent = keys;
      const description = document.createElement('td');
      description.textContent = what;
      row.append(key, description);
      return row;
    }),
  );
  const show = () => {
    if (!dialog.open) dialog.showModal();
  };
  button.addEventListener('click', show);
  return show;
}
