// SPDX-License-Identifier: MIT
// toolbar.js: the bar above the stage: the piece's title (saved on Enter or leaving the field,
// Escape takes the typing back), New (dialogs.js), the pieces kept in this browser
// (library-dialog.js), the examples, opening, saving and sharing the piece, undo and redo, the
// keyboard shortcuts.
import { EXAMPLES } from '../piece/examples.js';
import { titleProblem } from '../solver/rules.js';
import { composing } from './keyboard.js';
import { setProperty } from './page-writes.js';

// actions: {openExample(id), openFile(file), save(), share(), undo(), redo()}; core: the page's
// own module (samba.js), which judges a title typed in.
export function attachToolbar(elements, editor, core, actions) {
  const { example, open, openFile, save, share, undo, redo, title, skipToStage, stage } = elements;
  const showTitle = () => {
    if (document.activeElement !== title) setProperty(title, 'value', editor.choreography.title);
  };
  title.addEventListener('change', () => {
    if (editor.retitle(title.value, (text) => titleProblem(core, text))) title.value = editor.choreography.title;
    else title.value = editor.choreography.title;
  });
  title.addEventListener('keydown', (event) => {
    if (composing(event)) return;
    if (event.key === 'Enter') {
      event.preventDefault();
      title.blur();
    } else if (event.key === 'Escape') {
      title.value = editor.choreography.title;
      stage.focus();
    }
  });
  title.addEventListener('blur', showTitle);
  skipToStage.addEventListener('click', () => stage.focus());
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
    if (committed || choreography) {
      render();
      showTitle();
    }
  });
  render();
  showTitle();
}
