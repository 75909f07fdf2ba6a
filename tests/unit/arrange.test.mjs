// arrange.js: lines, circles and blocks with equal spacing, rearranged selections that keep their
// centre and their order, free places for new dancers, new pieces the core accepts.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { SPACING, arrangeSelection, arrangement, arrangementOnStage, freeSpot, newPiece } from '../../web/arrange.js';
import { STAGE } from '../../web/state.js';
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

test('an arrangement too large for the stage is squeezed onto it', () => {
  const places = arrangementOnStage('line', 40, [700, 480]);
  assert.ok(places.every(([x, y]) => x > 0 && x < STAGE.width && y > 0 && y < STAGE.height));
  const gaps = places.slice(1).map((point, i) => distance(point, places[i]));
  assert.ok(gaps.every((gap) => close(gap, gaps[0])) && gaps[0] < SPACING);
});

test('arranging a selection keeps its centre and the order of its dancers', () => {
  const points = [[50, 50], [500, 300], [120, 310], [300, 100], [420, 200], [700, 450]];
  const chosen = [1, 2, 3, 4];
  const center = centroid(chosen.map((i) => points[i]));
  const line = arrangeSelection(points, chosen, 'line');
  assert.deepEqual([...line.keys()].sort(), chosen);
  assert.ok(centroid([...line.values()]).every((value, axis) => close(value, center[axis])));
  // Left to right as they stood: 2 (x 120), 3 (300), 4 (420), 1 (500).
  const xs = [2, 3, 4, 1].map((i) => line.get(i)[0]);
  assert.ok(xs.every((x, k) => k === 0 || x > xs[k - 1]));
  const circle = arrangeSelection(points, chosen, 'circle');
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
  const spot = freeSpot(occupied, { spacing: 40 });
  assert.ok(occupied.every((point) => distance(point, spot) >= 40), `${spot}`);
  assert.ok(distance(spot, [400, 250]) < 100);
  // Placing one after another never puts two on one spot.
  const placed = [...occupied];
  for (let k = 0; k < 30; ++k) placed.push(freeSpot(placed));
  for (let a = 0; a < placed.length; ++a) for (let b = a + 1; b < placed.length; ++b) assert.ok(distance(placed[a], placed[b]) > 1, `${a} and ${b}`);
});

test('a new piece: the chosen count, arrangement at start and at end, on the stage, valid for the core', () => {
  for (const [start, end] of [['line', 'circle'], ['block', 'line'], ['circle', 'block']]) {
    for (const count of [1, 2, 6, 24, 100]) {
      const piece = newPiece({ count, start, end });
      assert.equal(piece.start.length, count);
      assert.deepEqual(piece.links, [], 'nobody holds hands yet');
      assert.equal(coreProblem(piece), '');
      for (const point of [...piece.start, ...piece.end]) assert.ok(point[0] >= 0 && point[0] <= STAGE.width && point[1] >= 0 && point[1] <= STAGE.height);
    }
  }
  const six = newPiece({ count: 6, start: 'line', end: 'circle' });
  assert.ok(six.start.every(([, y]) => y === six.start[0][1]), 'a line');
});
