// dialogs.js: the page's dialogs (native <dialog>: Escape closes them, the focus returns where it
// was): a new piece, the question before removing dancers while a key formation is edited, the
// question before opening a large piece, and the list of keyboard shortcuts.
import { ARRANGEMENTS, newPiece } from './arrange.js';
import { dancersPhrase } from './dancers.js';
import { formationName } from './editor.js';
import { composing } from './keyboard.js';
import { rules } from './rules.js';

// Calls act() when the dialog's form is submitted by the button of value `value`: on the
// submission itself, within the click's handling, not on the dialog's close event, which the
// browser fires a task later (a wait for the page to settle begun between the two missed the
// change: the browser tests of New and of Delete failed so, now and then).
function onSubmitBy(dialog, value, act) {
  dialog.querySelector('form').addEventListener('submit', (event) => {
    if (event.submitter?.value === value) act();
  });
}

// The New dialog: how many dancers, how they stand at the start and at the end. `created(piece)`
// receives the new choreography. Enter in a field creates (the form's first button, the one an
// implicit submission would press, is Cancel).
export function attachNewDialog(elements, created) {
  const { newDialog: dialog, newCount: count, newStart: start, newEnd: end, new: open, newCreate: create } = elements;
  for (const select of [start, end]) for (const kind of ARRANGEMENTS) select.add(new Option(kind, kind));
  start.value = 'line';
  end.value = 'circle';
  count.max = String(rules().limits.maxDancers);
  open.addEventListener('click', () => {
    dialog.returnValue = '';
    dialog.showModal();
    count.select();
  });
  dialog.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter' || composing(event) || event.shiftKey || event.ctrlKey || event.altKey || event.metaKey) return;
    if (event.target instanceof HTMLButtonElement) return;
    event.preventDefault();
    create.form.requestSubmit(create);
  });
  onSubmitBy(dialog, 'create', () => {
    const dancers = Math.round(Number(count.value));
    if (!(dancers >= 1 && dancers <= rules().limits.maxDancers)) return;
    created(newPiece({ count: dancers, start: start.value, end: end.value }), `${dancers} ${dancers === 1 ? 'dancer' : 'dancers'} from a ${start.value} to a ${end.value}`);
  });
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
