// SPDX-License-Identifier: MIT
// selection-panel.js: what is selected, in words, and what can be done with it: arrange the
// selected dancers in a line, a circle or a block (in the formation being edited), make the two of
// them hold hands or let go, make them a section (a colour of their own), give them a straight path
// (or take it back), delete them.
import { dancerName, dancersPhrase, sectionColor } from '../piece/dancers.js';
import { formationName } from '../piece/editor.js';
import { hasLink } from '../piece/state.js';
import { setAttribute, setProperty, setText } from './page-writes.js';

export function attachSelectionPanel(elements, editor, deleteSelected) {
  const { selectionSummary: summary, selectionTools: tools, arrangeLine, arrangeCircle, arrangeBlock, link, makeSection, straightPath, delete: remove } = elements;

  let shown = null; // what the panel shows: redrawn only when one of these changes

  function render() {
    const { choreography, selection, pin, formation } = editor;
    const showing = { selection, pin, formation, time: editor.time, dancers: choreography.dancers, links: choreography.links, pins: choreography.pins };
    if (shown && Object.keys(showing).every((key) => showing[key] === shown[key])) return;
    shown = showing;
    const where = formation !== null ? ` in ${formationName(choreography, formation)}` : ` at t = ${editor.time.toFixed(2)}`;
    if (pin !== null && choreography.pins[pin]) {
      const { dancer, t } = choreography.pins[pin];
      setText(summary, `The pin of ${dancerName(choreography, dancer)} at t = ${t.toFixed(2)}.`);
    } else if (selection.length > 0) {
      setText(summary, `${dancersPhrase(choreography, selection)}${where}.`);
    } else {
      setText(summary, 'Nothing selected: click a dancer, shift-click or drag a box for several, Ctrl+A for everyone.');
    }
    setProperty(tools, 'hidden', selection.length === 0 && pin === null);
    const arrangeable = selection.length >= 2 && formation !== null;
    for (const button of [arrangeLine, arrangeCircle, arrangeBlock]) setProperty(button, 'disabled', !arrangeable);
    const pair = selection.length === 2;
    setProperty(link, 'disabled', !pair);
    setText(link, pair && hasLink(choreography, selection[0], selection[1]) ? 'Let go' : 'Hold hands');
    setProperty(makeSection, 'disabled', selection.length === 0);
    setProperty(straightPath, 'disabled', selection.length === 0);
    setAttribute(straightPath, 'aria-pressed', String(selection.length > 0 && selection.every((i) => choreography.dancers[i]?.straight === true)));
    setProperty(remove, 'disabled', selection.length === 0 && pin === null);
    setText(remove, pin !== null ? 'Delete pin' : selection.length > 1 ? 'Delete dancers' : 'Delete dancer');
  }
  editor.listen((changes) => {
    if (changes.selection || changes.choreography || changes.time) render();
  });
  render();

  arrangeLine.addEventListener('click', () => editor.arrange('line'));
  arrangeCircle.addEventListener('click', () => editor.arrange('circle'));
  arrangeBlock.addEventListener('click', () => editor.arrange('block'));
  link.addEventListener('click', () => editor.toggleLink());
  straightPath.addEventListener('click', () => editor.toggleStraight());
  makeSection.addEventListener('click', () => {
    const members = editor.selection;
    const color = sectionColor(editor.choreography, members);
    editor.recolor(members, color);
    editor.say(`${dancersPhrase(editor.choreography, members)} now form a section of their own colour.`);
  });
  remove.addEventListener('click', deleteSelected);
}
