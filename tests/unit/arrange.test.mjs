// SPDX-License-Identifier: MIT
// arrange.js: lines, circles and blocks with equal spacing, rearranged selections that keep their
// centre and their order, free places for new dancers, new pieces the core accepts.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { arrangeSelection, arrangement, arrangementOnStage, freeSpot, newPiece } from '../../web/piece/arrange.js';
import { coreProblem } from './core.mjs';

const distance = ([ax, ay], [bx, by]) => Math.hypot(ax - bx, ay - by);
const close = (a, b, tolerance = 1e-9) => Math.abs(a - b) <= tolerance;
const centroid = (points) => [0, 1].map((axis) => points.reduce((sum, point) => sum + point[axis], 0) / points.length);

test('a line, a circle and a block: neighbours one spacing apart, centred where asked', () => {
  const line = arrangement('line', 5, [400, 250], 50);
  line.forEach((point, i) => assert.deepEqual(point, [300 + 50 * i, 250]));
  for (const count of [2, 3, 7, 12]) {
    // A circle's places are kept to a millionth of a unit (state.js engineNeutral).
    const circle = arrangement('circle', count, [400, 250], 50);
    const radius = distance(circle[0], [400, 250]);
    circle.forEach((point, i) => {
      assert.ok(point.every((value) => value === Math.round(value * 1e6) / 1e6), 'to a millionth');
      assert.ok(close(distance(point, [400, 250]), radius, 2e-6), 'on one circle');
      assert.ok(close(distance(point, circle[(i + 1) % count]), 50, 2e-6), 'neighbours a spacing apart');
    });
    assert.ok(close(circle[0][0], 400) && circle[0][1] < 250, 'the first at the top');
    assert.ok(centroid(circle).every((value, axis) => close(value, [400, 250][axis], 2e-6)));
  }
  const block = arrangement('block', 7, [400, 250], 40);
  // 7 dancers: rows of 3 (ceil(sqrt(7))), the last row of one, centred.
  assert.deepEqual(block, [[360, 210], [400, 210], [440, 210], [360, 250], [400, 250], [440, 250], [400, 290]]);
});

// A 12 x 8 m stage at 50 units a metre, corner (0, 0); the spacing limit 0.75 m (37.5 units).
const DANCE = { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] };
const FIELD = { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, corner: [0, 0] };
const inside = (stage, [x, y]) => x >= stage.corner[0] && x <= stage.corner[0] + stage.width * stage.scale && y >= stage.corner[1] && y <= stage.corner[1] + stage.depth * stage.scale;

test('an arrangement is made in the stage’s units: 1.2 m apart, closer where the stage is small, never under the limit', () => {
  const gapsOf = (places) => places.slice(1).map((point, i) => distance(point, places[i]));
  // 8 in a line: 1.2 m (60 units) apart, moved onto the stage from a centre near its corner.
  const eight = arrangementOnStage('line', 8, [590, 390], DANCE, 0.75);
  assert.ok(gapsOf(eight.places).every((gap) => close(gap, 60)));
  assert.ok(eight.places.every((place) => inside(DANCE, place)));
  // 16 in a line: 18 m at 1.2 m; the 12 m stage holds them 12 / 15.5 m apart (the outer two a
  // quarter spacing inside the edges), over the 0.75 m limit.
  const sixteen = arrangementOnStage('line', 16, [300, 200], DANCE, 0.75);
  assert.ok(gapsOf(sixteen.places).every((gap) => close(gap, 600 / 15.5)), `${gapsOf(sixteen.places)}`);
  assert.ok(sixteen.places.every((place) => inside(DANCE, place)));
  // 17 would be closer than the limit (12 / 16.5 m): refused, saying why.
  const seventeen = arrangementOnStage('line', 17, [300, 200], DANCE, 0.75);
  assert.equal(seventeen.places, undefined);
  assert.equal(seventeen.problem, 'a line of 17 dancers at least 0.75 m apart (the spacing limit) takes 12.4 m across, and the stage is 12 m wide');
  // A spacing limit of 0.5 m lets 24 fit (12 / 23.5 m apart); a block of 48 (7 rows) fits at the usual 1.2 m (6.5 spacings in 8 m).
  assert.ok(gapsOf(arrangementOnStage('line', 24, [300, 200], DANCE, 0.5).places).every((gap) => close(gap, 600 / 23.5)));
  const block = arrangementOnStage('block', 48, [300, 200], DANCE, 0.75);
  assert.ok(close(block.spacing, 60) && block.places.every((place) => inside(DANCE, place)));
  // On a football field, marchers two steps (3.75 ft) apart.
  const marchers = arrangementOnStage('block', 48, [450, 200], FIELD, 0.75);
  assert.ok(close(marchers.spacing, 3.75 * 2.5), `${marchers.spacing}`);
});

test('arranging a selection keeps its centre and the order of its dancers', () => {
  const points = [[50, 50], [500, 300], [120, 310], [300, 100], [420, 200], [700, 450]];
  const chosen = [1, 2, 3, 4];
  const center = centroid(chosen.map((i) => points[i]));
  const line = arrangeSelection(points, chosen, 'line', DANCE, 0.75).places;
  assert.deepEqual([...line.keys()].sort(), chosen);
  assert.ok(centroid([...line.values()]).every((value, axis) => close(value, center[axis])));
  // Left to right as they stood: 2 (x 120), 3 (300), 4 (420), 1 (500).
  const xs = [2, 3, 4, 1].map((i) => line.get(i)[0]);
  assert.ok(xs.every((x, k) => k === 0 || x > xs[k - 1]));
  const circle = arrangeSelection(points, chosen, 'circle', DANCE, 0.75).places;
  const radius = distance(circle.get(1), center);
  for (const i of chosen) assert.ok(close(distance(circle.get(i), center), radius));
  // Each dancer goes to the circle's place nearest its own direction from the centre: the places in
  // clockwise order are taken by the dancers in clockwise order.
  const clockwise = (place) => (Math.atan2(place[1] - center[1], place[0] - center[0]) + 2.5 * Math.PI) % (2 * Math.PI);
  const byPlace = [...chosen].sort((a, b) => clockwise(circle.get(a)) - clockwise(circle.get(b)));
  const byDancer = [...chosen].sort((a, b) => clockwise(points[a]) - clockwise(points[b]));
  assert.deepEqual(byPlace, byDancer);
});

test('a new dancer’s place is free: at least the spacing from every dancer, nearest the centre', () => {
  const occupied = [[400, 250], [430, 250], [370, 250], [400, 280], [400, 220]];
  const box = { left: 0, top: 0, right: 800, bottom: 500 };
  const spot = freeSpot(occupied, box, 40);
  assert.ok(occupied.every((point) => distance(point, spot) >= 40), `${spot}`);
  assert.ok(distance(spot, [400, 250]) < 100);
  // Placing one after another never puts two on one spot.
  const placed = [...occupied];
  for (let k = 0; k < 30; ++k) placed.push(freeSpot(placed, box, 40));
  for (let a = 0; a < placed.length; ++a) for (let b = a + 1; b < placed.length; ++b) assert.ok(distance(placed[a], placed[b]) > 1, `${a} and ${b}`);
});

test('a new piece: the chosen count, arrangement at start and at end, on the stage, valid for the core', () => {
  for (const [start, end] of [['line', 'circle'], ['block', 'line'], ['circle', 'block']]) {
    for (const count of [1, 2, 6, 24, 100]) {
      const made = newPiece({ count, start, end, stage: FIELD, limits: { spacing: 0.75, speed: 3 } });
      const piece = made.choreography;
      assert.equal(piece.start.length, count);
      assert.deepEqual(piece.links, [], 'nobody holds hands yet');
      assert.equal(coreProblem(piece), '');
      assert.deepEqual(piece.stage, { ...FIELD, hashes: 'college' }, 'on the stage in use');
      for (const point of [...piece.start, ...piece.end]) assert.ok(inside(FIELD, point));
    }
  }
  const six = newPiece({ count: 6, start: 'line', end: 'circle', title: 'Six', stage: DANCE, timing: { tempo: 96, counts: 32 }, limits: { spacing: 0.75, speed: 3 } }).choreography;
  assert.ok(six.start.every(([, y]) => y === six.start[0][1]), 'a line');
  assert.equal(six.title, 'Six');
  assert.equal(six.timing.tempo, 96, 'the timing in use is kept');
  assert.match(newPiece({ count: 30, start: 'line', end: 'block', stage: DANCE, limits: { spacing: 0.75, speed: 3 } }).problem, /^a line of 30 dancers/);
});
