// SPDX-License-Identifier: MIT
// timing.js and the pure parts of exports.js: counts in eights, counts typed in, the length of a
// piece at its tempo, a place across the centre line and from the front for each audience side, and
// the CSV of places at every count.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { placesCsv, stagePlace } from '../../web/io/exports.js';
import { countAt, countLabel, durationSeconds, parseCount, secondsAt, timeOfCount, timingOf } from '../../web/piece/timing.js';
import { solver } from './core.mjs';

test('counts in eights: count 21 is eight 3, count 5; count 8 ends eight 1', () => {
  assert.equal(countLabel(1), '1-1');
  assert.equal(countLabel(8), '1-8');
  assert.equal(countLabel(9), '2-1');
  assert.equal(countLabel(21), '3-5');
  assert.equal(countLabel(21.99), '3-5', 'a count lasts until the next one');
  assert.equal(countLabel(25), '4-1');
  for (const text of ['9', ' 2-1 ', '2 - 1']) assert.equal(parseCount(text), 9, text);
  assert.equal(parseCount('3-5'), 21);
  for (const text of ['', '2-9', '-1', 'x', '1.5', '2-']) assert.equal(parseCount(text), null, text);
});

test('the timing of a piece: the core’s defaults, counts and seconds at its tempo', () => {
  // Without `timing`, the core's: 8 counts at 120 bpm, 4 s as the app always played.
  const defaults = timingOf({});
  assert.deepEqual(defaults, solver.validate('{"start": [[0, 0]], "end": [[0, 0]]}').choreography.timing);
  assert.equal(durationSeconds(defaults), 4);
  const timing = timingOf({ timing: { tempo: 120, counts: 24 } });
  assert.equal(durationSeconds(timing), 12);
  for (const count of [1, 9, 17, 25]) assert.equal(countAt(timing, timeOfCount(timing, count)), count);
  assert.equal(secondsAt(timing, timeOfCount(timing, 9)), 4, 'count 9 is 8 counts of half a second in');
});

test('a place across the centre line and from the front, for each side the audience sits', () => {
  // 12 x 8 units from (0, 0), 50 file units a unit: the centre line at x = 300, the edges at 0, 400.
  const stage = { width: 12, depth: 8, unit: 'm', scale: 50, corner: [0, 0] };
  const at = [100, 150];
  assert.deepEqual(stagePlace({ ...stage, audience: 'bottom' }, at), { across: -4, fromFront: 5 });
  assert.deepEqual(stagePlace({ ...stage, audience: 'none' }, at), { across: -4, fromFront: 5 });
  assert.deepEqual(stagePlace({ ...stage, audience: 'top' }, at), { across: -4, fromFront: 3 });
  assert.deepEqual(stagePlace({ ...stage, audience: 'left' }, at), { across: -1, fromFront: 2 });
  assert.deepEqual(stagePlace({ ...stage, audience: 'right' }, at), { across: -1, fromFront: 10 });
});

test('the CSV holds one row per dancer and count, at the places of the paths', () => {
  const choreography = { start: [[0, 0], [100, 0]], end: [[0, 400], [100, 400]], dancers: [{ name: 'Ana' }, { name: '' }], pins: [], links: [], timing: { tempo: 90, counts: 16 } };
  const stage = { width: 4, depth: 8, unit: 'ft', audience: 'bottom', scale: 50, corner: [-50, 0] };
  // Two frames: straight lines from start to end.
  const result = { n: 2, frames: Float64Array.from([0, 0, 100, 0, 0, 400, 100, 400]) };
  const lines = placesCsv(choreography, result, stage).trimEnd().split('\n');
  assert.equal(lines[0], 'dancer,name,count,eight,seconds,across_ft,from_front_ft,side,area,x,y');
  assert.equal(lines.length, 1 + 2 * 17);
  // Count 9 of 16 is halfway: 8 counts at 90 bpm, 5.333 s; 4 ft from the front, half way back, 1 ft
  // left of the centre line as the audience sees it: the performer's right.
  assert.equal(lines[9], '1,"Ana",9,"2-1",5.333,-1,4,"1 ft stage right","stage right",0,200');
  // At the back edge, 1 ft right of the centre line seen from the audience: upstage left.
  assert.equal(lines[18], '2,"Dancer 2",1,"1-1",0,1,8,"1 ft stage left","upstage left",100,0');
});
