// toolbar.js: the bar above the stage: the piece's name, New (dialogs.js), the examples, opening,
// saving and sharing the piece, undo and redo, the keyboard shortcuts.
import { EXAMPLES } from './examples.js';
import { setProperty } from './page-writes.js';

// actions: {openExample(id), openFile(file), save(), share(), undo(), redo()}
export function attachToolbar(elements, editor, actions) {
  const { example, open, openFile, save, share, undo, redo } = elements;
  for (const { id, title } of EXAMPLES) example.add(new Option(title, id));
  // The menu of examples names none of them once one is open: the piece's name says what is open.
  example.addEventListener('change', () => {
    const id = example.value;
    example.value = '';
    if (id) actions.openExample(id);
  });
  open.addEventListener('click', () => openFile.click());
  openFile.addEventListener('change', () => {
    const [file] = openFile.files;
    openFile.value = '';
    if (file) actions.openFile(file);
  });
  save.addEventListener('click', actions.save);
  share.addEventListener('click', actions.share);
  undo.addEventListener('click', actions.undo);
  redo.addEventListener('click', actions.redo);

  const render = () => {
    setProperty(undo, 'disabled', !editor.history.canUndo);
    setProperty(redo, 'disabled', !editor.history.canRedo);
  };
  editor.listen(({ committed, choreography }) => {
    if (committed || choreography) render();
  });
  render();
}
