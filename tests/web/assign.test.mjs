// SPDX-License-Identifier: MIT
// assign.test.mjs: "Assign end places" on the example "A line to a circle", as a person uses it: the
// total travel drops, the straight paths from start to end cross far less (15 pairs before; after,
// only the two pairs near the line's ends that the least squared travel itself crosses), the
// steadied paths cross less, a selected dancer keeps its end place, and Undo brings the old places
// back in one step.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, loadExample, result, runApp, selection, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// Whether segments pq and rs cross at a point inside both.
function cross(p, q, r, s) {
  const side = (a, b, c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  return side(p, q, r) * side(p, q, s) < 0 && side(r, s, p) * side(r, s, q) < 0;
}

const squared = (p, q) => (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2;

// Pairs of dancers whose straight paths from start to end cross; with `needless`, only those whose
// exchange of end places would not add squared travel.
function straightCrossings({ start, end }, { needless = false } = {}) {
  let count = 0;
  for (let i = 0; i < start.length; ++i)
    for (let j = i + 1; j < start.length; ++j) {
      const exchangeCosts = squared(start[i], end[j]) + squared(start[j], end[i]) - squared(start[i], end[i]) - squared(start[j], end[j]);
      count += cross(start[i], end[i], start[j], end[j]) && (!needless || exchangeCosts <= 1e-9);
    }
  return count;
}

// Pairs of dancers whose drawn (steadied) paths cross somewhere.
function pathCrossings(frames) {
  let count = 0;
  const n = frames[0].length;
  for (let i = 0; i < n; ++i)
    for (let j = i + 1; j < n; ++j) {
      let crossed = false;
      for (let a = 0; a + 1 < frames.length && !crossed; ++a)
        for (let b = 0; b + 1 < frames.length && !crossed; ++b)
          crossed = cross(frames[a][i], frames[a + 1][i], frames[b][j], frames[b + 1][j]);
      count += crossed;
    }
  return count;
}

const travel = ({ start, end }) => start.reduce((sum, p, i) => sum + squared(p, end[i]), 0);
const sortedPlaces = (places) => places.map((p) => p.join(',')).sort();

test('Assign end places uncrosses the line to a circle; Undo restores it', () =>
  runApp(session, {}, async ({ page }) => {
    await loadExample(page, 'line-to-circle');
    const original = await state(page);
    const drawnBefore = pathCrossings((await result(page)).frames);
    assert.equal(straightCrossings(original), 15, 'the example as it comes crosses');

    await page.getByRole('button', { name: 'Assign end places' }).click();
    await settle(page);
    const assigned = await state(page);
    assert.equal(straightCrossings(assigned, { needless: true }), 0);
    assert.ok(straightCrossings(assigned) <= 2, `${straightCrossings(assigned)} pairs of straight paths cross`);
    const drop = Math.round(100 * (1 - travel(assigned) / travel(original)));
    assert.ok(drop >= 30, `travel ${travel(original)} -> ${travel(assigned)}`);
    assert.deepEqual(assigned.start, original.start);
    assert.deepEqual(sortedPlaces(assigned.end), sortedPlaces(original.end), 'the same end places, given to other dancers');
    assert.deepEqual(assigned.links, original.links);
    const drawnAfter = pathCrossings((await result(page)).frames);
    assert.ok(drawnAfter < drawnBefore, `crossing pairs of drawn paths ${drawnBefore} -> ${drawnAfter}`);
    assert.match(await statusText(page), new RegExp(`Reassigned the end places: the total squared travel is ${drop}% less`));

    // Assigned again: nothing to change, and no undo step is added.
    await page.getByRole('button', { name: 'Assign end places' }).click();
    await settle(page);
    assert.match(await statusText(page), /nothing changed/);

    await page.getByRole('button', { name: 'Undo' }).click();
    await settle(page);
    assert.deepEqual(await state(page), original);
  }));

test('a selected dancer keeps its end place', () =>
  runApp(session, {}, async ({ page }) => {
    await loadExample(page, 'line-to-circle');
    const original = await state(page);
    // Select the last dancer as a person would: focus the stage, Shift+N (the previous dancer from none).
    await page.locator('#stage').focus();
    await page.keyboard.press('Shift+N');
    const { dancers } = await selection(page);
    assert.equal(dancers.length, 1);
    const [kept] = dancers;
    await page.getByRole('button', { name: 'Assign end places' }).click();
    await settle(page);
    const assigned = await state(page);
    assert.deepEqual(assigned.end[kept], original.end[kept]);
    assert.ok(travel(assigned) < travel(original));
    assert.match(await statusText(page), /kept its places/);
  }));
