// SPDX-License-Identifier: MIT
// keyboard.js: the page's shortcuts. A key goes to the page only where no control owns it: a text
// field keeps its typing, Ctrl+Z and the clipboard keys; a button, a select or a link keeps Space
// and Enter; a select or a slider keeps its arrows. Ctrl+Z and Ctrl+Y undo and redo from anywhere
// else, a select or a button included, and from a text field nothing has been typed in since it
// took the focus (it has nothing of its own to undo).
const NUDGE = 5; // stage units an arrow key moves the selection
const NUDGE_FAR = 25; // with Shift
const PAN = 40; // CSS pixels Ctrl+arrow moves the view

export const SHORTCUTS = [
  ['Space', 'Play or pause (where no button or field has the focus)'],
  ['← →', 'The previous or next formation; on the stage with dancers selected: move them'],
  ['Page Up, Page Down', 'The previous or next formation'],
  ['↑ ↓ ← → on the stage', `Move the selected dancers (${NUDGE} units; with Shift ${NUDGE_FAR})`],
  ['N, Shift+N', 'Select the next or the previous dancer'],
  ['Enter on the stage', 'Name the selected dancer'],
  ['Ctrl+A', 'Select every dancer'],
  ['Ctrl+C, Ctrl+V', 'Copy the selected dancers’ places; paste them into another formation'],
  ['Delete', 'Delete the selected dancers, the selected pin, or the key formation being edited'],
  ['Escape', 'Unselect'],
  ['+, −, 0', 'Zoom in, zoom out, fit the piece in view (also Ctrl+wheel and pinching)'],
  ['Ctrl+arrow keys', 'Move the view (also the wheel and two fingers)'],
  ['Ctrl+Z; Ctrl+Shift+Z or Ctrl+Y', 'Undo; redo'],
  ['?', 'This list'],
];

const TEXT_TYPES = new Set(['text', 'search', 'url', 'tel', 'email', 'password', 'number']);

function typingIn(target) {
  if (target instanceof HTMLTextAreaElement || target?.isContentEditable) return true;
  return target instanceof HTMLInputElement && TEXT_TYPES.has(target.type);
}

// Space and Enter press a button, open a select, follow a link, toggle a checkbox.
function ownsSpace(target) {
  if (!(target instanceof Element)) return false;
  if (target instanceof HTMLInputElement) return target.type !== 'range';
  return target.matches('button, select, summary, a[href], [role=button], [role=checkbox], [role=switch]');
}

function ownsArrows(target) {
  if (target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && ['range', 'radio', 'color'].includes(target.type);
}

const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

// Whether a key press belongs to an input method's composition (a name typed in kana, say), whose
// Enter and Escape commit or cancel it. Safari sends the Enter that commits after compositionend,
// with isComposing false but keyCode 229.
export function composing(event) {
  return event.isComposing || event.keyCode === 229;
}

// actions: {undo, redo, deleteSelected, showKeys, nameSelected, zoomIn, zoomOut, fit, pan(dx, dy)};
// the rest are the editor's own.
export function attachKeyboard(stageCanvas, editor, actions) {
  let nudging = false;
  const valueOnFocus = new WeakMap();
  document.addEventListener('focusin', (event) => {
    if (typingIn(event.target)) valueOnFocus.set(event.target, event.target.value);
  });

  document.addEventListener('keydown', (event) => {
    if (event.defaultPrevented || document.querySelector('dialog[open]')) return;
    const { target, key } = event;
    const typing = typingIn(target);
    const lower = key.toLowerCase();
    if ((event.ctrlKey || event.metaKey) && !event.altKey) {
      const typed = typing && valueOnFocus.get(target) !== target.value;
      if (typed || (typing && lower !== 'z' && lower !== 'y')) return;
      if (lower === 'z') {
        event.preventDefault();
        if (event.shiftKey) actions.redo();
        else actions.undo();
      } else if (lower === 'y') {
        event.preventDefault();
        actions.redo();
      } else if (lower === 'a') {
        event.preventDefault();
        editor.selectAll();
      } else if (ARROWS[key] && !typing) {
        event.preventDefault();
        // The view moves the other way from the stage's content: Ctrl+→ shows what lies right.
        actions.pan(-ARROWS[key][0] * PAN, -ARROWS[key][1] * PAN);
      }
      return;
    }
    if (typing || event.altKey) return;
    const onStage = target === stageCanvas;
    if (key === ' ') {
      if (ownsSpace(target)) return;
      event.preventDefault();
      editor.togglePlay();
    } else if (key === 'Escape') {
      editor.clearSelection();
    } else if (key === '?') {
      event.preventDefault();
      actions.showKeys();
    } else if (key === 'Delete' || key === 'Backspace') {
      event.preventDefault();
      actions.deleteSelected();
    } else if (key === 'PageUp' || key === 'PageDown') {
      event.preventDefault();
      editor.stepFormation(key === 'PageUp' ? -1 : 1);
    } else if (ARROWS[key]) {
      if (ownsArrows(target)) return;
      if (onStage && editor.selection.length > 0) {
        event.preventDefault();
        const step = event.shiftKey ? NUDGE_FAR : NUDGE;
        const [dx, dy] = ARROWS[key];
        editor.nudge(dx * step, dy * step);
        nudging = true;
      } else if (key === 'ArrowLeft' || key === 'ArrowRight') {
        event.preventDefault();
        editor.stepFormation(key === 'ArrowLeft' ? -1 : 1);
      }
    } else if (lower === 'n' && !event.ctrlKey) {
      event.preventDefault();
      editor.selectNext(event.shiftKey ? -1 : 1);
    } else if (key === 'Enter' && onStage) {
      event.preventDefault();
      actions.nameSelected();
    } else if (key === '+' || key === '=') {
      actions.zoomIn();
    } else if (key === '-') {
      actions.zoomOut();
    } else if (key === '0') {
      actions.fit();
    }
  });

  // A held arrow key moves the selection in one undo step, finished when the key is let go.
  document.addEventListener('keyup', (event) => {
    if (nudging && ARROWS[event.key]) {
      nudging = false;
      editor.finishGesture();
    }
  });
  stageCanvas.addEventListener('blur', () => {
    if (nudging) {
      nudging = false;
      editor.finishGesture();
    }
  });

  // Ctrl+C and Ctrl+V outside text fields copy and paste the selected dancers' places, through the
  // system clipboard (as text) so they also travel between tabs.
  document.addEventListener('copy', (event) => {
    if (typingIn(event.target) || (editor.selection.length === 0 && event.target !== stageCanvas)) return;
    const text = editor.copyPlaces();
    if (text === null) return;
    event.clipboardData.setData('text/plain', text);
    event.preventDefault();
  });
  document.addEventListener('paste', (event) => {
    if (typingIn(event.target)) return;
    event.preventDefault();
    editor.pastePlaces(event.clipboardData.getData('text/plain'));
  });
}
