// SPDX-License-Identifier: MIT
// Snapping to the grid: with "Snap places to the grid" on, a start, end or key-formation place
// dragged with the mouse lands on the nearest point of the grid drawn (half metres on a 12 x 8 m
// stage), and the rest of the selection moves as much; off, a place goes where it is dropped.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, mouseDrag, openFile, runApp, settle, shiftClick, state } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// A 12 x 8 m stage from (0, 0), 50 file units to the metre: its half-metre grid points are the
// multiples of 25 units.
const PIECE = {
  start: [[100, 100], [300, 300]],
  end: [[500, 100], [500, 300]],
  formations: [{ t: 0.5, at: [[300, 60], [300, 340]] }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
};
const HALF_METRE = 25;
const onGrid = ([x, y]) => [x, y].every((value) => Math.abs(value / HALF_METRE - Math.round(value / HALF_METRE)) < 1e-9);

// The point dropped on (the mouse goes to whole pixels: within a pixel of it) lies within half a
// grid step of the place, on each axis.
const nearestTo = (place, dropped) => place.every((value, k) => Math.abs(value - dropped[k]) <= HALF_METRE / 2 + 1);

test('snapping on: dragged start and key-formation places land on the half-metre grid', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'grid.json');
    // The fitted view draws the half-metre grid (25 units are more than 6 pixels), which places snap to.
    assert.ok(HALF_METRE * (await page.evaluate(() => window.sambaApp.view().scale)) >= 6);
    await page.click('#snap-grid');
    assert.equal(await page.isChecked('#snap-grid'), true);

    const dropped = [163, 138];
    await mouseDrag(page, [100, 100], dropped);
    let piece = await state(page);
    assert.ok(onGrid(piece.start[0]), `start ${piece.start[0]} on the grid`);
    assert.ok(nearestTo(piece.start[0], dropped), `start ${piece.start[0]} nearest ${dropped}`);
    assert.deepEqual(piece.start[1], [300, 300], 'the other dancer stays');

    // Two selected: the one dragged lands on the grid, the other moves as much.
    const before = piece.start;
    await shiftClick(page, before[1]);
    await mouseDrag(page, before[0], [before[0][0] + 40, before[0][1] + 61]);
    piece = await state(page);
    assert.ok(onGrid(piece.start[0]), `start ${piece.start[0]} on the grid`);
    const moved = [piece.start[0][0] - before[0][0], piece.start[0][1] - before[0][1]];
    assert.notDeepEqual(moved, [0, 0]);
    assert.deepEqual(piece.start[1], [before[1][0] + moved[0], before[1][1] + moved[1]], 'the selection moves together');

    await page.locator('.keyframe').first().click();
    await settle(page);
    const key = [337, 47];
    await mouseDrag(page, [300, 60], key);
    piece = await state(page);
    assert.ok(onGrid(piece.formations[0].at[0]), `key place ${piece.formations[0].at[0]} on the grid`);
    assert.ok(nearestTo(piece.formations[0].at[0], key));
  }));

test('snapping off: a dragged place goes where it is dropped', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'grid.json');
    assert.equal(await page.isChecked('#snap-grid'), false);
    await page.click('#go-end');
    await settle(page);
    const dropped = [463, 138];
    await mouseDrag(page, [500, 100], dropped);
    const { end } = await state(page);
    assert.ok(end[0].every((value, k) => Math.abs(value - dropped[k]) <= 1), `end ${end[0]} where dropped`);
    assert.ok(!onGrid(end[0]), `end ${end[0]} not snapped`);
    // Turned on and off again: not snapped.
    await page.click('#snap-grid');
    await page.click('#snap-grid');
    await mouseDrag(page, end[0], [437, 163]);
    assert.ok(!onGrid((await state(page)).end[0]));
  }));
