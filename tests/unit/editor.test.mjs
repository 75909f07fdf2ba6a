// SPDX-License-Identifier: MIT
// editor.js, the page's logic without a page: selection, the formation being edited, names, moving
// with the keys, copy and paste between formations, arranging, deleting, key formations and the
// status line, each checked against the piece it must leave (and the core's validator).
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { Editor, readPlaces } from '../../web/piece/editor.js';
import { nameProblem } from '../../web/solver/rules.js';
import { withDefaults } from '../../web/piece/state.js';
import { coreProblem, solver } from './core.mjs';

const piece = () =>
  withDefaults({
    start: [[100, 100], [200, 100], [300, 100], [400, 100]],
    end: [[100, 400], [200, 400], [300, 400], [400, 400]],
    links: [],
  });
// What the page asks of a name typed in: the core's rule.
const coreName = (name) => nameProblem(solver, name);
// Every dancer straight from start to end: the places at time t.
const straight = (editor) => (t) => editor.choreography.start.map(([x, y], i) => [x + (editor.choreography.end[i][0] - x) * t, y + (editor.choreography.end[i][1] - y) * t]);

test('names: a good one is one undo step; one too long or with control characters is refused with a message', () => {
  const editor = new Editor(piece());
  assert.equal(editor.rename(1, 'Ben', coreName), '');
  assert.equal(editor.choreography.dancers[1].name, 'Ben');
  const before = editor.choreography;
  assert.match(editor.rename(1, 'x'.repeat(101), coreName), /at most 100/);
  assert.match(editor.rename(1, 'tab\there', coreName), /control characters/);
  assert.equal(editor.choreography, before, 'the piece is unchanged');
  assert.equal(editor.status.problem, true);
  assert.match(editor.status.text, /Ben keeps the name/);
  editor.undo();
  assert.equal(editor.choreography.dancers[1].name, '');
});

test('selection: click, shift-click, everyone, next and previous dancer (wrapping round)', () => {
  const editor = new Editor(piece());
  editor.select([2]);
  editor.toggle(0);
  assert.deepEqual(editor.selection, [0, 2]);
  editor.toggle(2);
  assert.deepEqual(editor.selection, [0]);
  editor.selectAll();
  assert.deepEqual(editor.selection, [0, 1, 2, 3]);
  editor.select([3]);
  editor.selectNext(1);
  assert.deepEqual(editor.selection, [0], 'after the last, the first');
  editor.selectNext(-1);
  assert.deepEqual(editor.selection, [3]);
  assert.match(editor.status.text, /Dancer 4 \(4 of 4\), at 400, 100 in the start/);
  editor.clearSelection();
  assert.deepEqual(editor.selection, []);
});

test('arrow keys move the selection in the formation being edited: a held key is one undo step', () => {
  const editor = new Editor(piece());
  editor.setFormation('end');
  editor.select([1, 2]);
  for (let k = 0; k < 4; ++k) editor.nudge(5, 0);
  editor.nudge(0, -25);
  editor.finishGesture();
  assert.deepEqual(editor.choreography.end, [[100, 400], [220, 375], [320, 375], [400, 400]]);
  assert.deepEqual(editor.choreography.start, piece().start);
  editor.undo();
  assert.deepEqual(editor.choreography.end, piece().end);
  editor.setTime(0.3);
  editor.nudge(5, 0);
  assert.deepEqual(editor.choreography, piece(), 'between formations nothing moves');
  assert.match(editor.status.text, /choose a formation first/);
});

test('copy places in one formation, paste them into another, onto the same or the selected dancers', () => {
  const editor = new Editor(piece());
  editor.select([0, 1]);
  const copied = editor.copyPlaces();
  editor.setFormation('end');
  editor.clearSelection();
  editor.pastePlaces(copied);
  assert.deepEqual(editor.choreography.end.slice(0, 2), [[100, 100], [200, 100]], 'onto the dancers they came from');
  editor.select([2, 3]);
  editor.pastePlaces(copied);
  assert.deepEqual(editor.choreography.end, [[100, 100], [200, 100], [100, 100], [200, 100]], 'onto the selection, in order');
  assert.equal(coreProblem(editor.choreography), '');
  editor.undo();
  editor.undo();
  assert.deepEqual(editor.choreography, piece(), 'each paste one step');
});

test('a paste that does not fit the selection, or is not copied places, changes nothing and says why', () => {
  const editor = new Editor(piece());
  editor.select([0, 1]);
  const copied = editor.copyPlaces();
  editor.setFormation('end');
  editor.select([0, 1, 2]);
  editor.pastePlaces(copied);
  assert.deepEqual(editor.choreography, piece());
  assert.match(editor.status.text, /Nothing was pasted: 2 places were copied but 3 are selected/);
  for (const text of ['', 'hello', '{"format": "samba-places", "places": [{"dancer": 0, "at": [1e300, 2]}]}', '[[1, 2]]', 'x'.repeat(2 << 20)]) {
    editor.pastePlaces(text);
    assert.deepEqual(editor.choreography, piece(), text.slice(0, 40));
    assert.equal(editor.status.problem, true);
  }
  assert.match(readPlaces('{"format": "samba-places", "version": 1, "places": [{"dancer": 0, "at": [1, "2"]}]}', 4), /damaged/);
  assert.match(readPlaces(JSON.stringify({ format: 'samba-places', places: Array.from({ length: 5 }, (_, dancer) => ({ dancer, at: [0, 0] })) }), 4), /more than the piece has dancers/);
});

test('arrange the selection in a line, a circle or a block in the formation being edited', () => {
  const editor = new Editor(piece());
  editor.setFormation('end');
  editor.select([0]);
  editor.arrange('circle');
  assert.deepEqual(editor.choreography, piece(), 'one dancer is no circle');
  editor.selectAll();
  editor.arrange('circle');
  const { end } = editor.choreography;
  const center = [0, 1].map((axis) => end.reduce((sum, point) => sum + point[axis], 0) / 4);
  const radii = end.map(([x, y]) => Math.hypot(x - center[0], y - center[1]));
  assert.ok(radii.every((r) => Math.abs(r - radii[0]) < 1e-9), 'on one circle');
  assert.ok(Math.abs(center[0] - 250) < 1e-9 && Math.abs(center[1] - 400) < 1e-9, 'about where they stood');
  assert.deepEqual(editor.choreography.start, piece().start);
});

test('Delete while a key formation is edited asks first; then it removes the dancers from the whole piece', () => {
  const editor = new Editor(piece());
  editor.setTime(0.5);
  editor.addFormation(straight(editor));
  assert.equal(editor.formation, 0);
  editor.select([1]);
  assert.equal(editor.deleteSelection(), 'confirm');
  assert.equal(editor.dancerCount, 4, 'nothing removed before the answer');
  assert.equal(editor.deleteSelection({ confirmed: true }), 'done');
  assert.equal(editor.dancerCount, 3);
  assert.equal(editor.choreography.formations[0].at.length, 3);
  editor.setFormation('start');
  editor.select([0]);
  assert.equal(editor.deleteSelection(), 'done', 'in the start formation it does not ask');
  editor.selectAll();
  assert.equal(editor.deleteSelection(), 'nothing', 'a piece keeps one dancer');
  assert.equal(editor.dancerCount, 2);
  editor.setFormation(0);
  editor.clearSelection();
  editor.deleteSelection();
  assert.equal(editor.choreography.formations, undefined, 'with nothing selected, Delete removes the key formation');
});

test('Add formation at the end of the piece goes halfway back, not on top of the end', () => {
  const editor = new Editor(piece());
  editor.setTime(1);
  editor.addFormation(straight(editor));
  assert.deepEqual(editor.choreography.formations.map(({ t }) => t), [0.5]);
  editor.setFormation('end');
  editor.addFormation(straight(editor));
  assert.deepEqual(editor.choreography.formations.map(({ t }) => t), [0.5, 0.75]);
  editor.setFormation('start');
  editor.addFormation(straight(editor));
  editor.setTime(0.6);
  editor.addFormation(straight(editor));
  assert.deepEqual(editor.choreography.formations.map(({ t }) => t), [0.25, 0.5, 0.6, 0.75]);
  editor.choreography.formations.forEach(({ t, at }) => assert.deepEqual(at, straight(editor)(t)));
  editor.setTime(0.5004);
  editor.addFormation(straight(editor));
  assert.equal(editor.choreography.formations.length, 4, 'none on top of the one at 0.5');
  assert.equal(editor.formation, 1);
});

test('previous and next formation, and the time: formations are found at their time, playback pauses on a choice', () => {
  const editor = new Editor(piece());
  editor.setTime(0.4);
  editor.addFormation(straight(editor));
  editor.setFormation('start');
  const visited = [];
  for (let k = 0; k < 3; ++k) {
    editor.stepFormation(1);
    visited.push(editor.formation);
  }
  assert.deepEqual(visited, [0, 'end', 'end']);
  editor.stepFormation(-1);
  assert.equal(editor.formation, 0);
  editor.setTime(0.2);
  assert.equal(editor.formation, null);
  editor.stepFormation(-1);
  assert.equal(editor.formation, 'start');
  editor.play();
  editor.setTime(0.3, { playback: true });
  assert.equal(editor.playing, true);
  editor.setFormation('end');
  assert.equal(editor.playing, false);
  editor.play();
  assert.equal(editor.time, 0, 'playing from the end starts again');
});

test('messages: news lasts until the next edit, a problem until the next choice, a bad link’s until the next edit', () => {
  const editor = new Editor(piece());
  editor.addDancer();
  assert.match(editor.status.text, /Added Dancer 5/);
  editor.select([0]);
  assert.match(editor.status.text, /Added Dancer 5/, 'still true after a click');
  editor.rename(0, 'Ana', coreName);
  assert.equal(editor.status.text, '', 'gone with the next edit');
  editor.arrange('line');
  assert.equal(editor.status.problem, true);
  editor.select([0, 1]);
  assert.equal(editor.status.text, '', 'a problem goes once something else is chosen');
  editor.warn('This link cannot be opened', { untilCommit: true });
  editor.select([2]);
  editor.setTime(0.5);
  assert.match(editor.status.text, /link/);
  editor.undo();
  assert.equal(editor.status.text, 'Undid: renamed Dancer 1 “Ana”. Redo (Ctrl+Shift+Z) does it again.', 'Undo says what it undid, in place of the link’s message');
  // A gesture's message outlives the gesture's end.
  editor.addPin(0, 0.5, [150, 250]);
  editor.finishGesture();
  assert.match(editor.status.text, /Pinned/);
});

test('a new dancer stands in a free place, the same in every formation, and is selected', () => {
  const editor = new Editor(piece());
  editor.setTime(0.5);
  editor.addFormation(straight(editor));
  editor.addDancer();
  const { start, end, formations } = editor.choreography;
  const place = start[4];
  assert.deepEqual(end[4], place);
  assert.deepEqual(formations[0].at[4], place);
  for (const points of [start, end, formations[0].at]) points.slice(0, 4).forEach((point) => assert.ok(Math.hypot(point[0] - place[0], point[1] - place[1]) >= 40));
  assert.deepEqual(editor.selection, [4]);
  editor.addDancer([10, 20]);
  assert.deepEqual(editor.choreography.start[5], [10, 20]);
});

test('Undo and Redo say what they undid and redid: the first thing said after each edit, or its own words', () => {
  const editor = new Editor(piece());
  editor.selectAll();
  editor.arrange('circle');
  editor.select([1]);
  editor.say('Dancer 2 (2 of 4).');
  editor.rename(1, 'Bo', coreName);
  editor.recolor([0], '#112233');
  editor.undo();
  assert.equal(editor.status.text, 'Undid: recoloured Dancer 1. Redo (Ctrl+Shift+Z) does it again.');
  editor.undo();
  assert.equal(editor.status.text, 'Undid: renamed Dancer 2 “Bo”. Redo (Ctrl+Shift+Z) does it again.');
  editor.undo();
  assert.match(editor.status.text, /^Undid: Arranged 4 dancers in a circle in the start, 1\.2 m apart\. Redo/, 'the arrangement’s own message, not the selection’s said after it');
  editor.redo();
  assert.match(editor.status.text, /^Redid: Arranged 4 dancers in a circle in the start, 1\.2 m apart\.$/);
  editor.redo();
  assert.equal(editor.status.text, 'Redid: renamed Dancer 2 “Bo”.');
  // A new edit after an undo drops what could be redone, labels included.
  editor.undo();
  editor.addDancer();
  editor.undo();
  assert.match(editor.status.text, /^Undid: Added Dancer 5/);
});

test('mirror: the selection, else everyone, across the centre line of the formation edited; straight paths toggle', () => {
  const editor = new Editor(piece());
  const before = editor.choreography.start;
  editor.select([0]);
  editor.mirror([400, 250], 0);
  assert.deepEqual(editor.choreography.start[0], [800 - before[0][0], before[0][1]]);
  assert.deepEqual(editor.choreography.start.slice(1), before.slice(1));
  editor.clearSelection();
  editor.mirror([400, 250], 1);
  assert.deepEqual(editor.choreography.start.map(([, y]) => y), before.map(([, y]) => 500 - y));
  assert.match(editor.status.text, /^Mirrored every dancer across the centre line in the start\./);
  editor.select([1, 2]);
  editor.toggleStraight();
  assert.deepEqual(editor.choreography.dancers.map((d) => d.straight === true), [false, true, true, false]);
  editor.select([2]);
  editor.toggleStraight();
  assert.deepEqual(editor.choreography.dancers.map((d) => d.straight === true), [false, true, false, false]);
  assert.equal('straight' in editor.choreography.dancers[2], false, 'written only for a dancer kept straight');
});
