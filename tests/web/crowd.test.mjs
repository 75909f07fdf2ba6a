// crowd.test.mjs: the app with a crowd, as a person uses it. A piece of 5000 dancers opens from a
// file and plays (from the keyboard) with the time moving forward drawing after drawing; a drone of
// the 1000-drone example is dragged with the mouse and its place follows; the 1000 drones are
// assigned their places while the page keeps drawing. How fast (drawings a
// second, the main thread's long tasks) is measured by build-scripts/bench-crowd.mjs
// (docs/benchmarks.md), not asserted here: timings on a shared machine are not a test's to judge.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { dragDrone, measurePlayback, openBlock5000 } from './crowds.mjs';
import { launch, loadExample, runApp, settle, state, toScreen } from './harness.mjs';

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

// The roster of 1000 drones is built a hundred rows a task (roster.js), so that opening the piece
// does not hold the page: every row comes, and the last drone, clicked on the stage, is selected in
// its row and named from the keyboard, and the table of places follows.
test('the roster of the 1000 drones comes whole and follows the stage', { timeout: 300000 }, () =>
  runApp(session, {}, async ({ page }) => {
    await loadExample(page, 'drone-show');
    const rows = page.locator('#roster-list .dancer');
    await page.waitForFunction(() => document.querySelectorAll('#roster-list .dancer').length === 1000);
    await page.waitForFunction(() => document.querySelector('#roster-list .dancer:last-child .name').placeholder === 'Dancer 1000');
    const piece = await state(page);
    const [x, y] = await toScreen(page, piece.start[999]);
    await page.mouse.click(x, y);
    await page.waitForFunction(() => document.querySelector('#roster-list .dancer:last-child .mark').getAttribute('aria-pressed') === 'true');
    assert.equal(await rows.locator('.mark[aria-pressed="true"]').count(), 1);
    await page.keyboard.press('Enter');
    await page.keyboard.type('Last drone');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal((await state(page)).dancers[999].name, 'Last drone');
    // The table of places for screen readers comes whole too, a few hundred rows at a time.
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
