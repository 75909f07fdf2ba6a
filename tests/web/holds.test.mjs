// SPDX-License-Identifier: MIT
// Holds in counts: "Hold" keeps the formation edited for the counts typed beside it (a key formation
// with the same places that many counts later, or earlier for the end), and the dancers stand still
// through the hold as drawn and played; a hold typed wrong or too long is refused with a message and
// the piece kept.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openFile, placeAt, runApp, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// Eight counts at 120 bpm; four dancers from a line to a diamond, steadied by SAMBA.
const PIECE = {
  start: [[100, 300], [200, 300], [300, 300], [400, 300]],
  end: [[250, 100], [350, 200], [250, 300], [150, 200]],
  timing: { tempo: 120, counts: 8 },
};

async function hold(page, counts) {
  await page.fill('#hold-counts', counts);
  await page.click('#hold-formation');
  await settle(page);
}

// The greatest distance of any dancer, at times sampled through [t0, t1], from its place in `places`.
async function drift(page, places, t0, t1) {
  let worst = 0;
  for (let k = 0; k <= 20; ++k) {
    const t = t0 + ((t1 - t0) * k) / 20;
    for (let i = 0; i < places.length; ++i) {
      const [x, y] = await placeAt(page, i, t);
      worst = Math.max(worst, Math.hypot(x - places[i][0], y - places[i][1]));
    }
  }
  return worst;
}

test('Hold keeps the start for 2 counts and the end for 3: the dancers stand still through each', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'diamond.json');
    await page.click('#go-start');
    await hold(page, '2');
    let piece = await state(page);
    // Count 3 of 8 is t = 2 / 8.
    assert.deepEqual(piece.formations, [{ t: 0.25, at: PIECE.start }]);
    assert.match(await statusText(page), /^The start holds for 2 counts, from 1-1 to 1-3/);
    assert.equal((await page.evaluate(() => window.sambaApp.selection())).formation, 0, 'the hold’s formation is edited');

    await page.click('#go-end');
    await hold(page, '3');
    piece = await state(page);
    assert.deepEqual(piece.formations, [{ t: 0.25, at: PIECE.start }, { t: 0.625, at: PIECE.end }]);
    assert.match(await statusText(page), /^The end holds for 3 counts, from 1-6 to 2-1/);

    assert.ok((await drift(page, PIECE.start, 0, 0.25)) < 1e-6, 'still through the first two counts');
    assert.ok((await drift(page, PIECE.end, 0.625, 1)) < 1e-6, 'still through the last three');
    assert.ok((await drift(page, PIECE.start, 0.4, 0.4)) > 10, 'and moving between');
  }));

test('a hold that is not a whole number of counts, or runs into the next formation, is refused', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'diamond.json');
    const before = await state(page);
    await page.click('#go-start');
    await hold(page, '0');
    assert.equal(await statusText(page), 'A hold is a whole number of counts, 1 or more.');
    await hold(page, '1.5');
    assert.equal(await statusText(page), '“1.5” is not a number of counts. A hold is a whole number of counts, 1 or more.');
    await hold(page, '8');
    assert.equal(await statusText(page), 'The start cannot hold 8 counts: the end is 8 counts away.');
    await page.click('#go-end');
    await hold(page, '9');
    assert.equal(await statusText(page), 'The end cannot hold 9 counts: the start is 8 counts away.');
    assert.deepEqual(await state(page), before);
  }));
