// SPDX-License-Identifier: MIT
// The pure edits of state.js: each returns a new piece the core's validator accepts, changes only
// what it says and leaves its input untouched; History makes one undo step per commit.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { coreProblem, random, solver } from './core.mjs';
import {
  History,
  addDancer,
  addFormation,
  addPin,
  changeSettings,
  deleteDancers,
  deleteFormation,
  deletePin,
  formationAt,
  formationsInOrder,
  movePin,
  placesOf,
  recolorDancers,
  renameDancer,
  retimeFormation,
  setPlaces,
  toggleLink,
  withDefaults,
} from '../../web/piece/state.js';

// Freezes a piece all the way down, so that an edit that writes into its input throws.
function frozen(value) {
  if (value && typeof value === 'object') Object.values(value).forEach(frozen);
  return Object.freeze(value);
}

const three = () =>
  frozen(
    withDefaults({
      start: [[100, 100], [200, 100], [300, 100]],
      end: [[100, 400], [200, 400], [300, 400]],
      formations: [{ t: 0.5, at: [[150, 250], [250, 250], [350, 250]] }],
      pins: [{ dancer: 1, t: 0.5, at: [250, 250] }, { dancer: 2, t: 0.25, at: [320, 180] }],
      settings: { motion: 'sam' },
    }),
  );

test('withDefaults fills in what the core fills in when it reads a file', () => {
  const start = [[1, 2], [3, 4], [5, 6]];
  const end = [[7, 8], [9, 10], [11, 12]];
  const read = solver.validate(JSON.stringify({ start, end })).choreography;
  // The core writes every field; the page leaves out an empty `formations`, as files before them did,
  // and the stage, timing and limits of a piece without them (the core fills them in each time).
  delete read.formations;
  delete read.stage;
  delete read.timing;
  delete read.limits;
  assert.deepEqual(withDefaults({ start, end }), read);
  const stage = { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] };
  const timing = { tempo: 96, counts: 32, offset: 1.5, audio: 'song.ogg' };
  const staged = solver.validate(JSON.stringify({ start, end, stage, timing })).choreography;
  delete staged.formations;
  delete staged.limits;
  assert.deepEqual(withDefaults({ start, end, stage, timing }), staged);
});

test('setPlaces moves only the given dancers in the given formation, and pins at a key formation with them', () => {
  const piece = three();
  const moved = setPlaces(piece, 0, new Map([[1, [260, 240]]]));
  assert.deepEqual(moved.formations[0].at, [[150, 250], [260, 240], [350, 250]]);
  assert.deepEqual(moved.pins[0].at, [260, 240], 'the pin of dancer 1 at t = 0.5 moved with it');
  assert.deepEqual(moved.pins[1], piece.pins[1]);
  assert.equal(moved.start, piece.start, 'the start is shared, not copied');
  assert.equal(coreProblem(moved), '');
  const atEnd = setPlaces(piece, 'end', new Map([[0, [90, 410]], [2, [310, 390]]]));
  assert.deepEqual(atEnd.end, [[90, 410], [200, 400], [310, 390]]);
  assert.equal(atEnd.formations, piece.formations);
});

test('a new dancer stands at its place in every formation; a two- or three-dancer motion falls back to SAMBA', () => {
  const piece = addDancer(three(), [500, 300]);
  assert.equal(piece.start.length, 4);
  for (const formation of formationsInOrder(piece)) assert.deepEqual(placesOf(piece, formation)[3], [500, 300], String(formation));
  assert.deepEqual(piece.dancers[3], { name: '', color: '' });
  assert.equal(piece.settings.motion, 'samba', 'SAM moves three dancers only');
  assert.equal(coreProblem(piece), '');
});

test('deleting dancers removes them from every formation, their links and pins, and renumbers the rest', () => {
  const piece = frozen(toggleLink(three(), 0, 2));
  const kept = deleteDancers(piece, [1]);
  assert.deepEqual(kept.start, [[100, 100], [300, 100]]);
  assert.deepEqual(kept.formations[0].at, [[150, 250], [350, 250]]);
  assert.deepEqual(kept.links, [[0, 1]], 'links 0-1 and 1-2 went with dancer 1; 0-2 is now 0-1');
  assert.deepEqual(kept.pins, [{ dancer: 1, t: 0.25, at: [320, 180] }]);
  assert.equal(kept.settings.motion, 'samba');
  assert.equal(coreProblem(kept), '');
  assert.deepEqual(deleteDancers(piece, [0, 2]).start, [[200, 100]]);
});

test('pins: added, moved with the key formation at their time, deleted', () => {
  const piece = three();
  const pinned = addPin(piece, 0, 0.5, [140, 260]);
  assert.deepEqual(pinned.pins.at(-1), { dancer: 0, t: 0.5, at: [140, 260] });
  assert.deepEqual(pinned.formations[0].at[0], [140, 260], 'the key formation at t = 0.5 agrees with the pin');
  assert.equal(coreProblem(pinned), '');
  const moved = movePin(pinned, 0, [255, 245]);
  assert.deepEqual(moved.pins[0].at, [255, 245]);
  assert.deepEqual(moved.formations[0].at[1], [255, 245]);
  assert.deepEqual(deletePin(moved, 0).pins, moved.pins.slice(1));
});

test('key formations: added in time order, retimed strictly inside their neighbours, deleted', () => {
  const piece = three();
  const early = addFormation(piece, 0.25, [[1, 1], [2, 2], [3, 3]]);
  assert.equal(early.index, 0);
  assert.deepEqual(early.choreography.formations.map(({ t }) => t), [0.25, 0.5]);
  assert.deepEqual(early.choreography.formations[0].at[2], [320, 180], 'the pin of dancer 2 at t = 0.25 keeps its place');
  assert.equal(coreProblem(early.choreography), '');
  assert.equal(addFormation(piece, 0.5, [[0, 0], [0, 0], [0, 0]]), null, 'a time already taken');
  assert.equal(addFormation(piece, 1, [[0, 0], [0, 0], [0, 0]]), null, 'the end is not a key formation');
  const two = early.choreography;
  assert.equal(retimeFormation(two, 0, 0.9).formations[0].t, 0.499, 'stops before its neighbour');
  assert.equal(retimeFormation(two, 1, 2).formations[1].t, 0.999, 'stops before the end');
  assert.equal(retimeFormation(two, 0, 0.1).formations[0].t, 0.1);
  const none = deleteFormation(deleteFormation(two, 1), 0);
  assert.equal('formations' in none, false, 'no formations: no field, as in files before them');
  assert.equal(formationAt(two, 0.25), 0);
  assert.equal(formationAt(two, 0.3), null);
  assert.equal(formationAt(two, 0), 'start');
});

test('names, colours, links and settings change only what they name', () => {
  const piece = three();
  assert.deepEqual(renameDancer(piece, 1, 'Ben').dancers.map(({ name }) => name), ['', 'Ben', '']);
  assert.deepEqual(recolorDancers(piece, [0, 2], '#123456').dancers.map(({ color }) => color), ['#123456', '', '#123456']);
  assert.deepEqual(toggleLink(toggleLink(piece, 0, 2), 2, 0).links, piece.links);
  assert.equal(changeSettings(piece, { radius: 99 }).settings.radius, 99);
  assert.equal(changeSettings(piece, { radius: 99 }).settings.frames, piece.settings.frames);
});

test('a long random sequence of edits keeps every piece valid for the core', () => {
  const next = random(4242);
  const point = () => [Math.round(next() * 800), Math.round(next() * 500)];
  let piece = frozen(withDefaults({ start: [point(), point()], end: [point(), point()] }));
  for (let step = 0; step < 400; ++step) {
    const n = piece.start.length;
    const dancer = Math.floor(next() * n);
    const formations = formationsInOrder(piece);
    const roll = next();
    if (roll < 0.2) piece = addDancer(piece, point());
    else if (roll < 0.3 && n > 1) piece = deleteDancers(piece, [dancer]);
    else if (roll < 0.5) piece = setPlaces(piece, formations[Math.floor(next() * formations.length)], new Map([[dancer, point()]]));
    else if (roll < 0.6) piece = addPin(piece, dancer, Math.round(next() * 998 + 1) / 1000, point());
    else if (roll < 0.65 && piece.pins.length) piece = movePin(piece, Math.floor(next() * piece.pins.length), point());
    else if (roll < 0.7 && piece.pins.length) piece = deletePin(piece, 0);
    else if (roll < 0.8) piece = addFormation(piece, Math.round(next() * 998 + 1) / 1000, piece.start.map(() => point()))?.choreography ?? piece;
    else if (roll < 0.85 && piece.formations) piece = retimeFormation(piece, 0, next());
    else if (roll < 0.9 && piece.formations) piece = deleteFormation(piece, piece.formations.length - 1);
    else if (roll < 0.95 && n > 1) piece = toggleLink(piece, 0, n - 1);
    else piece = changeSettings(piece, { motion: ['dynamic', 'spiral', 'sam'].includes(piece.settings.motion) ? 'samba' : piece.settings.motion });
    frozen(piece);
    assert.equal(coreProblem(piece), '', `after step ${step}`);
  }
});

test('History: one undo step per commit, a preview and its commit are one step, a cancelled preview none', () => {
  const a = three();
  const history = new History(a);
  const b = renameDancer(a, 0, 'Ana');
  assert.equal(history.commit(b), true);
  assert.equal(history.commit(renameDancer(b, 0, 'Ana')), false, 'an equal piece is no step');
  history.preview(setPlaces(b, 'start', new Map([[0, [1, 1]]])));
  history.preview(setPlaces(b, 'start', new Map([[0, [2, 2]]])));
  history.commit(history.present);
  const c = history.present;
  history.preview(setPlaces(c, 'end', new Map([[0, [5, 5]]])));
  history.cancelPreview();
  assert.equal(history.present, c);
  assert.equal(history.undo(), true);
  assert.equal(history.present, b, 'the whole drag undone at once');
  assert.equal(history.undo(), true);
  assert.equal(history.present, a);
  assert.equal(history.undo(), false);
  assert.equal(history.redo(), true);
  assert.equal(history.redo(), true);
  assert.equal(history.present, c);
  history.commit(renameDancer(c, 1, 'Ben'));
  assert.equal(history.canRedo, false, 'a new edit drops the redo steps');
});
