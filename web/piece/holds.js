// SPDX-License-Identifier: MIT
// holds.js: a formation held for some counts before the dancers move on, as a key formation with
// the same places that many counts after it (before it, for the end: the dancers arrive early and
// stand). The core keeps the dancers still between two formations with the same places: its path
// through held places is monotone in each coordinate, so flat between equal ones, and SAMBA's passes
// leave samples between equal held places where they are.
import { formationName } from './editor.js';
import { addFormation, formationTime, formationsInOrder, placesOf } from './state.js';
import { countAt, countLabel, timingOf } from './timing.js';

// The choreography with `formation` held for `counts` counts: {choreography, index} of the key
// formation added, or {problem} saying why it cannot be (the piece is not changed).
export function holdFormation(choreography, formation, counts) {
  const timing = timingOf(choreography);
  if (!Number.isInteger(counts) || counts < 1) return { problem: 'A hold is a whole number of counts, 1 or more.' };
  const from = formationTime(choreography, formation);
  const backwards = formation === 'end';
  const t = (from * timing.counts + (backwards ? -counts : counts)) / timing.counts;
  const order = formationsInOrder(choreography);
  const at = order.indexOf(formation);
  const neighbour = order[backwards ? at - 1 : at + 1];
  const limit = formationTime(choreography, neighbour);
  if (backwards ? t <= limit : t >= limit) {
    const room = Math.abs(limit - from) * timing.counts;
    return { problem: `${capitalized(formationName(choreography, formation))} cannot hold ${counts} counts: ${formationName(choreography, neighbour)} is ${Number(room.toFixed(2))} counts away.` };
  }
  const added = addFormation(choreography, t, placesOf(choreography, formation));
  return added ?? { problem: 'There is no room for another key formation there.' };
}

const capitalized = (text) => text.charAt(0).toUpperCase() + text.slice(1);

export function attachHolds(elements, editor) {
  const { holdFormation: button, holdCounts } = elements;
  button.addEventListener('click', () => {
    const { formation } = editor;
    if (formation === null) {
      editor.warn('Choose the formation to hold first: Start, End or a key formation on the timeline.');
      return;
    }
    const text = holdCounts.value.trim();
    const counts = /^\d{1,6}$/u.test(text) ? Number(text) : NaN;
    const held = holdFormation(editor.choreography, formation, counts);
    if (held.problem) {
      editor.warn(Number.isNaN(counts) ? `“${text.slice(0, 20)}” is not a number of counts. ${held.problem}` : held.problem);
      return;
    }
    const name = formationName(editor.choreography, formation);
    editor.commit(held.choreography);
    editor.setFormation(held.index);
    const timing = timingOf(editor.choreography);
    const [first, last] = formation === 'end' ? [held.index, 'end'] : [formation, held.index];
    const span = (f) => countLabel(countAt(timing, formationTime(editor.choreography, f)));
    editor.say(`${capitalized(name)} holds for ${counts} counts, from ${span(first)} to ${span(last)}: a key formation with the same places.`);
  });
}
