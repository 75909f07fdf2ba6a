// SPDX-License-Identifier: MIT
// view.js: stage to canvas and back is the identity, zooming keeps the point under the pointer,
// fitting shows the whole box centred, the scale stays within its limits.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { MAX_SCALE, MIN_SCALE, ViewTransform, contentBox } from '../../web/stage/view.js';
import { withDefaults } from '../../web/piece/state.js';
import './core.mjs';

const near = (p, q, tolerance = 1e-9) => Math.abs(p[0] - q[0]) <= tolerance && Math.abs(p[1] - q[1]) <= tolerance;

test('fit shows the whole box, centred, within the margin', () => {
  const view = new ViewTransform();
  view.resize(390, 280);
  const box = { left: -100, top: 0, right: 800, bottom: 500 };
  view.fit(box);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  assert.ok(x0 >= 0 && y0 >= 0 && x1 <= 390 && y1 <= 280, `box drawn from ${x0}, ${y0} to ${x1}, ${y1}`);
  assert.ok(Math.abs(x0 + x1 - 390) < 1e-9 && Math.abs(y0 + y1 - 280) < 1e-9, 'centred');
  // The tighter side (the width here: 900 units on 390 pixels) fills all but a small margin.
  assert.ok(x0 > 0 && x0 < 20, `margin ${x0}`);
});

test('zooming about a point keeps that point where it is; stage and canvas convert back and forth', () => {
  const view = new ViewTransform();
  view.resize(800, 600);
  view.fit({ left: 0, top: 0, right: 800, bottom: 500 });
  const pointer = [123, 456];
  const under = view.toStage(pointer);
  view.zoomAt(1.7, pointer);
  assert.ok(near(view.toCanvas(under), pointer));
  view.panBy(30, -12);
  assert.ok(near(view.toCanvas(under), [153, 444]));
  for (const point of [[0, 0], [412.5, -37.25], [1e6, 3]]) assert.ok(near(view.toStage(view.toCanvas(point)), point, 1e-6));
  for (let k = 0; k < 100; ++k) view.zoomAt(2);
  assert.equal(view.scale, MAX_SCALE);
  for (let k = 0; k < 100; ++k) view.zoomAt(0.5);
  assert.equal(view.scale, MIN_SCALE);
});

test('resizing keeps the centre of the view', () => {
  const view = new ViewTransform();
  view.resize(800, 600);
  view.fit({ left: 0, top: 0, right: 800, bottom: 500 });
  const center = view.toStage([400, 300]);
  view.resize(390, 700);
  assert.ok(near(view.toStage([195, 350]), center));
});

test('the box to fit holds the stage and every place of the piece', () => {
  const piece = withDefaults({ start: [[-50, 20]], end: [[900, 30]], pins: [{ dancer: 0, t: 0.5, at: [10, 640] }], formations: [{ t: 0.3, at: [[5, -70]] }] });
  assert.deepEqual(contentBox(piece, { width: 800, height: 500 }), { left: -50, top: -70, right: 900, bottom: 640 });
});
