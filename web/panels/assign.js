// SPDX-License-Identifier: MIT
// assign.js: the "Assign end places" action: who goes where. The core (src/core/tools/assignment.h,
// through samba.js) gives the places of the end formation and of every key formation to the dancers
// so that the total squared travel is the least; the selected dancers (e.g. the soloists, selected
// before) and every pinned dancer keep their own places. One undo step; a failure is said and the
// piece kept.
import { dancersPhrase } from '../piece/dancers.js';
import { describe } from '../piece/pieces.js';

// The piece with the places of `assigned` (the core's answer, a file) in its end and key formations,
// and nothing else of it touched.
function withPlacesOf(choreography, assigned) {
  const next = { ...choreography, end: assigned.end };
  if (choreography.formations) next.formations = choreography.formations.map((formation, k) => ({ ...formation, at: assigned.formations[k].at }));
  return next;
}

// reader: the worker that assigns (validator-client.js): a crowd takes seconds. While it works the
// button is disabled; an edit made meanwhile wins, and the assignment is dropped with a message.
export function attachAssign(button, editor, reader) {
  let done = Promise.resolve();
  async function assign() {
    const before = editor.choreography;
    const kept = [...editor.selection];
    button.disabled = true;
    let answer;
    try {
      answer = await reader.assign(before, kept);
    } catch (error) {
      editor.warn(`The end places cannot be assigned: ${describe(error)}. Your piece is unchanged.`);
      return;
    } finally {
      button.disabled = false;
    }
    if (editor.choreography !== before) {
      editor.say('The piece changed while the end places were being assigned: nothing was reassigned. Assign again to do it.');
      return;
    }
    const keeping = kept.length > 0 ? ` ${dancersPhrase(before, kept)} kept ${kept.length === 1 ? 'its' : 'their'} places.` : '';
    if (!editor.commit(withPlacesOf(before, answer.choreography))) {
      editor.say(`Every dancer already has the end places with the least travel: nothing changed.${keeping}`);
      return;
    }
    const drop = answer.travelBefore > 0 ? Math.round(100 * (1 - answer.travelAfter / answer.travelBefore)) : 0;
    editor.say(`Reassigned the end places: the total squared travel is ${drop}% less.${keeping} Undo puts them back.`);
  }
  button.addEventListener('click', () => {
    done = assign();
  });
  // Resolves once the last assignment asked for is answered and committed (for tests).
  return { settled: () => done };
}
