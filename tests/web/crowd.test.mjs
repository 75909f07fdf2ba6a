// SPDX-License-Identifier: MIT
// crowd.test.mjs: the app with a crowd, as a person uses it. A piece of 5000 dancers opens from a
// file and plays (from the keyboard) with the time moving forward drawing after drawing; a drone of
// the 1000-drone example is dragged with the mouse and its place follows; the 1000 drones are
// assigned their places while the page keeps drawing. How fast (drawings a
// second, the main thread's long tasks) is measured by build-scripts/bench-crowd.mjs
// (docs/history.md), not asserted here: timings on a shared machine are not a test's to judge.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { dragDrone, measurePlayback, openBlock5000 } from './crowds.mjs';
import { launch, loadExample, openFile, runApp, selection, settle, state, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

test('a piece of 5000 dancers opens and plays', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    await openBlock5000(page);
    const result = await page.evaluate(() => window.sambaApp.result());
    assert.equal(result.frames[0].length, 5000);
    const { drawings, times } = await measurePlayback(page);
    assert.ok(drawings >= 1, 'the dancers are drawn in motion');
    assert.ok(times.every((t, k) => (k === 0 ? t > 0 : t > times[k - 1])), 'the time moves forward');
  }));

test('a drone of the 1000-drone example follows a drag', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    const { piece, target, scale, moved } = await dragDrone(page);
    assert.equal(piece.start.length, 1000);
    assert.ok(Math.hypot(moved[0] - target[0], moved[1] - target[1]) * scale < 3, `dragged to ${moved}, let go at ${target}`);
  }));

// The roster of the 1000 drones has rows only for those in view (roster.js), so that opening the
// piece does not hold the page: the last drone, clicked on the stage, is selected; Enter on the stage
// takes the roster to its row to name it from the keyboard, and the table of places follows.
test('the roster of the 1000 drones shows the rows in view and follows the stage', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    await loadExample(page, 'drone-show');
    assert.equal(await page.textContent('#roster-heading'), 'Dancers (1000)');
    const rows = page.locator('#roster-list .dancer');
    const shown = await rows.count();
    assert.ok(shown > 0 && shown < 100, `${shown} rows`);
    const piece = await state(page);
    const [x, y] = await toScreen(page, piece.start[999]);
    await page.mouse.click(x, y);
    assert.deepEqual((await selection(page)).dancers, [999]);
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Name of dancer 1000');
    assert.equal(await page.evaluate(() => document.activeElement.closest('.dancer').querySelector('.mark').getAttribute('aria-pressed')), 'true');
    await page.keyboard.type('Last drone');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal((await state(page)).dancers[999].name, 'Last drone');
    assert.ok((await rows.count()) < 100, 'still only the rows in view');
    // The table of places for screen readers lists every drone, built a few rows at a time.
    await page.waitForFunction(() => document.querySelector('#places tbody tr:last-child th')?.textContent === 'Last drone');
    assert.equal(await page.locator('#places tbody tr').count(), 1000);
  }));

// The assignment of 1000 drones takes a good part of a second: it runs in a worker, so the page
// keeps drawing frames meanwhile, with the button disabled until the answer is in.
test('assigning the 1000 drones leaves the page drawing', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    await loadExample(page, 'drone-show');
    const before = await state(page);
    await page.evaluate(() => {
      window.framesWhileAssigning = 0;
      window.disabledWhileAssigning = true;
      const count = () => {
        if (/^Reassigned/.test(document.getElementById('status').textContent)) return;
        window.framesWhileAssigning += 1;
        window.disabledWhileAssigning &&= document.getElementById('assign-places').disabled;
        requestAnimationFrame(count);
      };
      document.getElementById('assign-places').addEventListener('click', () => requestAnimationFrame(count));
    });
    await page.getByRole('button', { name: 'Assign end places' }).click();
    await page.waitForFunction(() => /^Reassigned/.test(document.getElementById('status').textContent), null, { timeout: 120000 });
    await settle(page);
    const { frames, disabled } = await page.evaluate(() => ({ frames: window.framesWhileAssigning, disabled: window.disabledWhileAssigning }));
    assert.ok(frames >= 3, `${frames} frames drawn while assigning`);
    assert.ok(disabled, 'the button stays disabled until the answer');
    assert.ok(!(await page.locator('#assign-places').isDisabled()));
    assert.notDeepEqual((await state(page)).end, before.end);
  }));

// A 10,000-drone show written with every digit of its doubles, a key formation between: 1.15 MB of
// text, more than the megabyte the page once read at most. The drones are 2 m apart (100 units at
// the default 50 units to the metre), about 7 within the radius of each. It opens from the Open
// button (the solver preparing its memory meanwhile), and a click on the last drone's place selects it.
test('a file of 10,000 drones over a megabyte opens, and a click picks the last drone', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    const grid = (turn, scale) =>
      Array.from({ length: 10000 }, (_, i) => {
        const [c, r] = [i % 100, Math.floor(i / 100)];
        const [x, y] = [100 * (c - 49.5) + ((i * 0.6180339887498949) % 1) * 20, 100 * (r - 49.5) + ((i * 0.4142135623730951) % 1) * 20];
        return [6000 + scale * (Math.cos(turn) * x - Math.sin(turn) * y), 6000 + scale * (Math.sin(turn) * x + Math.cos(turn) * y)];
      });
    const piece = { start: grid(0, 1), end: grid(0.7, 0.6), formations: [{ t: 0.5, at: grid(0.35, 0.8) }], settings: { motion: 'linear' } };
    const text = JSON.stringify(piece);
    assert.ok(text.length > 1024 * 1024, `${text.length} bytes`);
    await openFile(page, text, 'drones-10000.json');
    const opened = await state(page);
    assert.equal(opened.start.length, 10000);
    // While the file was read, the whole computation's worker mapped the memory a crowd's steadied
    // paths take (solving.js): far more than these straight lines need (about 6 MB).
    const { bytes } = await page.evaluate(() => window.sambaApp.solverMemory());
    assert.ok(bytes >= 150 * text.length, `the solver's memory: ${bytes} bytes`);
    assert.deepEqual(opened.start[9999], piece.start[9999]);
    const [x, y] = await toScreen(page, opened.start[9999]);
    await page.mouse.click(x, y);
    assert.deepEqual((await selection(page)).dancers, [9999]);
  }));
