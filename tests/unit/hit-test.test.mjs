// SPDX-License-Identifier: MIT
// hit-test.js: a press near a dancer's mark takes the mark, even where its path runs closer, so
// grabbing a dancer never pins its path; the formation being edited comes first; paths are taken
// away from the marks; the grids find what a search over every mark and segment finds.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { sampleTrajectories } from '../../web/stage/curves.js';
import { hitTest, markRadius, nearestOnTrajectory } from '../../web/stage/hit-test.js';
import { withDefaults } from '../../web/piece/state.js';
import { ViewTransform } from '../../web/stage/view.js';
import './core.mjs';

// Dancer 0 walks straight from (100, 250) to (700, 250), dancer 1 from (600, 80) to (600, 420).
const piece = withDefaults({ start: [[100, 250], [600, 80]], end: [[700, 250], [600, 420]] });
const frames = [];
for (let k = 0; k <= 10; ++k) frames.push(100 + 60 * k, 250, 600, 80 + 34 * k);
const result = { n: 2, frames: Float64Array.from(frames) };

function scene(formation = 'start') {
  const view = new ViewTransform();
  view.resize(800, 500);
  view.fit({ left: 0, top: 0, right: 800, bottom: 500 });
  return { choreography: piece, result, view, formation, time: 0 };
}

test('a press 15 and 25 pixels from an end mark, on its path, takes the end mark', () => {
  const s = scene();
  const [ex, ey] = s.view.toCanvas([700, 250]);
  for (const offset of [0, 8, 15, 25]) {
    const hit = hitTest(s, [ex - offset, ey], 'mouse');
    assert.deepEqual(hit, { kind: 'mark', formation: 'end', dancer: 0 }, `${offset} px`);
  }
});

test('far from every mark a press on the path takes the path, at its time', () => {
  const s = scene();
  const [x, y] = s.view.toCanvas([400, 252]);
  const hit = hitTest(s, [x, y], 'mouse');
  assert.equal(hit.kind, 'trajectory');
  assert.equal(hit.dancer, 0);
  assert.ok(Math.abs(hit.t - 0.5) < 1e-9, `t = ${hit.t}`);
});

test('the formation being edited comes first where marks overlap; a finger reaches further than a mouse', () => {
  const s = scene('end');
  const [sx, sy] = s.view.toCanvas([600, 80]);
  assert.deepEqual(hitTest(s, [sx + 1, sy], 'mouse'), { kind: 'mark', formation: 'start', dancer: 1 });
  // Beyond twice a mouse's reach (the mark's radius and 4 pixels) and off every path: nothing.
  const beyond = 2 * (markRadius(s.view.scale) + 4) + 3;
  assert.equal(hitTest(s, [sx + beyond, sy - 3], 'mouse'), null);
  assert.deepEqual(hitTest(s, [sx + beyond, sy - 3], 'touch'), { kind: 'mark', formation: 'start', dancer: 1 });
  const both = withDefaults({ start: [[300, 300]], end: [[300, 300]] });
  for (const formation of ['start', 'end']) {
    const hit = hitTest({ ...scene(formation), choreography: both, result: null }, s.view.toCanvas([300, 300]), 'mouse');
    assert.deepEqual(hit, { kind: 'mark', formation, dancer: 0 });
  }
});

// ---- the grids give the answers of a search over everything ----

// A random crowd and its straight paths sampled at 11 frames, seeded (a linear congruential generator).
function crowdScene(n, seed) {
  let state = seed;
  const random = () => ((state = (state * 1103515245 + 12345) % 2147483648) / 2147483648);
  const start = Array.from({ length: n }, () => [800 * random(), 500 * random()]);
  const end = Array.from({ length: n }, () => [800 * random(), 500 * random()]);
  const flat = [];
  for (let k = 0; k <= 10; ++k) for (let i = 0; i < n; ++i) flat.push(start[i][0] + ((end[i][0] - start[i][0]) * k) / 10, start[i][1] + ((end[i][1] - start[i][1]) * k) / 10);
  const view = new ViewTransform();
  view.resize(800, 500);
  view.fit({ left: 0, top: 0, right: 800, bottom: 500 });
  view.zoomAt(1 + 3 * random());
  return { choreography: withDefaults({ start, end, links: [] }), result: { n, frames: Float64Array.from(flat) }, view, random };
}

// The search over every segment of every path, from the last dancer to the first.
function nearestByBruteForce(result, view, point, reach) {
  const { times, points } = sampleTrajectories(result);
  let best = null;
  let bestSquared = reach * reach;
  for (let i = points.length - 1; i >= 0; --i)
    for (let s = 1; s < times.length; ++s) {
      const [ax, ay] = view.toCanvas([points[i][2 * s - 2], points[i][2 * s - 1]]);
      const [bx, by] = view.toCanvas([points[i][2 * s], points[i][2 * s + 1]]);
      const [dx, dy] = [bx - ax, by - ay];
      const lengthSquared = dx * dx + dy * dy;
      const u = lengthSquared > 0 ? Math.min(Math.max(((point[0] - ax) * dx + (point[1] - ay) * dy) / lengthSquared, 0), 1) : 0;
      const squared = (ax + dx * u - point[0]) ** 2 + (ay + dy * u - point[1]) ** 2;
      if (squared < bestSquared) {
        bestSquared = squared;
        best = { dancer: i, t: times[s - 1] + (times[s] - times[s - 1]) * u };
      }
    }
  return best && best.t > 0 && best.t < 1 ? best : null;
}

test('the nearest path through the grid is the one a search of every segment finds', () => {
  for (const seed of [1, 2, 3, 4]) {
    const { result, view, random } = crowdScene(400, seed);
    let found = 0;
    for (let k = 0; k < 300; ++k) {
      const point = [800 * random(), 500 * random()];
      const expected = nearestByBruteForce(result, view, point, 6);
      const got = nearestOnTrajectory(result, view, point, 6);
      assert.deepEqual(got && { dancer: got.dancer, t: got.t }, expected, `seed ${seed}, point ${point}`);
      found += expected !== null;
    }
    assert.ok(found > 50, `${found} of 300 presses near a path`);
  }
});

test('the mark taken through the grid is the nearest within reach, the first of equals', () => {
  for (const seed of [5, 6]) {
    const scene = { ...crowdScene(2000, seed), formation: 'end', time: 0 };
    const { choreography, view, random } = scene;
    const reach = markRadius(view.scale) + 4;
    for (let k = 0; k < 300; ++k) {
      const point = [800 * random(), 500 * random()];
      let expected = null;
      let bestDistance = Infinity;
      choreography.end.forEach((place, dancer) => {
        const [x, y] = view.toCanvas(place);
        const distance = Math.hypot(point[0] - x, point[1] - y);
        if (distance <= reach && distance < bestDistance) [expected, bestDistance] = [dancer, distance];
      });
      if (expected !== null) assert.deepEqual(hitTest(scene, point, 'mouse'), { kind: 'mark', formation: 'end', dancer: expected });
    }
  }
});
