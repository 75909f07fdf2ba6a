// hit-test.js: a press near a dancer's mark takes the mark, even where its path runs closer, so
// grabbing a dancer never pins its path; the formation being edited comes first; paths are taken
// away from the marks.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { hitTest, markRadius } from '../../web/hit-test.js';
import { withDefaults } from '../../web/state.js';
import { ViewTransform } from '../../web/view.js';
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
