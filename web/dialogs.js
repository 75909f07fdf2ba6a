// dialogs.js: the page's dialogs (native <dialog>: Escape closes them, the focus returns where it
// was): a new piece, the question before removing dancers while a key formation is edited, the
// question before opening a large piece, and the list of keyboard shortcuts.
import { ARRANGEMENTS, newPiece } from './arrange.js';
import { dancersPhrase } from './dancers.js';
import { formationName } from './editor.js';
import { rules } from './rules.js';

// The New dialog: how many dancers, how they stand at the start and at the end. `created(piece)`
// receives the new choreography.
export function attachNewDialog(elements, created) {
  const { newDialog: dialog, newCount: count, newStart: start, newEnd: end, new: open } = elements;
  for (const select of [start, end]) for (const kind of ARRANGEMENTS) select.add(new Option(kind, kind));
  start.value = 'line';
  end.value = 'circle';
  count.max = String(rules().limits.maxDancers);
  open.addEventListener('click', () => {
    dialog.returnValue = '';
    dialog.showModal();
    count.select();
  });
  dialog.addEventListener('close', () => {
    if (dialog.returnValue !== 'create') return;
    const dancers = Math.round(Number(count.value));
    if (!(dancers >= 1 && dancers <= rules().limits.maxDancers)) return;
    created(newPiece({ count: dancers, start: start.value, end: end.value }), `${dancers} ${dancers === 1 ? 'dancer' : 'dancers'} from a ${start.value} to a ${end.value}`);
  });
}

// Deletes the selection, asking first when a key formation is being edited; the focus then goes
// to the stage (the button that was pressed may be disabled now). Returns the function that does it.
export function attachDeleteConfirmation(elements, editor) {
  const { confirmDialog: dialog, confirmText: text, stage } = elements;
  dialog.addEventListener('close', () => {
    if (dialog.returnValue === 'remove') editor.deleteSelection({ confirmed: true });
    stage.focus();
  });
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
      dialog.addEventListener('close', () => resolve(dialog.returnValue === 'open'), { once: true });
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
