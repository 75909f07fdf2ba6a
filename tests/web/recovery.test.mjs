// SPDX-License-Identifier: MIT
// A solver worker that fails recovers: an error escaping the worker, a computation that never ends
// and a module whose memory ran out each end with a message in the status line; the paths drawn
// stay those of the last piece computed; the worker is replaced and the next edit is computed. A
// long computation shows its progress (passes, error) and its Cancel button stops it.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, mouseDrag, openAdvanced, openFile, runApp, settle, state, statusText } from './harness.mjs';
import { PROGRESS_AFTER_MS } from '../../web/solver/solving.js';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const drawn = (page) => page.evaluate(() => window.sambaApp.result());

// Drags the first dancer's end place by (dx, dy), as a user does.
async function dragEnd(page, [dx, dy]) {
  const from = (await state(page)).end[0];
  await mouseDrag(page, from, [from[0] + dx, from[1] + dy]);
}

// The drawn paths are of the piece as it stands: they end where its end formation is.
async function drawnIsCurrent(page) {
  const { end } = await state(page);
  const { frames } = await drawn(page);
  return JSON.stringify(frames.at(-1)) === JSON.stringify(end);
}

const FAULTS = {
  throw: /The paths cannot be computed: the solver stopped with an error/,
  hang: /The paths cannot be computed: the solver worked 1\.5 s without finishing a pass/,
  memory: /The paths cannot be computed: the solver ran out of memory/,
};

for (const [fault, message] of Object.entries(FAULTS)) {
  test(`a worker that fails (${fault}) shows a message, keeps the drawing and computes the next edit`, () =>
    runApp(session, {}, async ({ page }) => {
      await dragEnd(page, [-40, 30]);
      const good = await drawn(page);
      assert.ok(await drawnIsCurrent(page));
      const restarts = await page.evaluate(() => window.sambaApp.solverRestarts());
      await page.evaluate(({ kind }) => {
        window.sambaApp.setSolverBudget(1500);
        window.sambaApp.forceSolverFault(kind);
      }, { kind: fault });
      await dragEnd(page, [30, 20]);
      await page.evaluate(() => {
        window.sambaApp.forceSolverFault(null);
        window.sambaApp.setSolverBudget(30000);
      });
      assert.match(await statusText(page), message);
      assert.ok(await page.locator('#status.problem').isVisible());
      assert.deepEqual(await drawn(page), good, 'the last good paths stay drawn');
      assert.equal(await drawnIsCurrent(page), false);
      assert.ok((await page.evaluate(() => window.sambaApp.solverRestarts())) > restarts);
      // The next edit is computed by the new worker.
      await dragEnd(page, [10, -10]);
      assert.ok(await drawnIsCurrent(page), 'a later edit is computed and drawn');
      assert.doesNotMatch(await statusText(page), /cannot be computed/);
    }));
}

// 120 dancers from a block to a circle: a second or more at 2000 frames, a few milliseconds at 30.
const DANCERS = 120;
const start = Array.from({ length: DANCERS }, (_, i) => [100 + 50 * (i % 12), 200 + 40 * Math.floor(i / 12)]);
const end = Array.from({ length: DANCERS }, (_, i) => {
  const angle = (2 * Math.PI * i) / DANCERS;
  return [400 + 260 * Math.cos(angle), 400 + 260 * Math.sin(angle)];
});

test('a long computation shows its passes and error, and Cancel stops it and keeps the drawing', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, { start, end, settings: { frames: 30 } }, 'block.json');
    const good = await drawn(page);
    await openAdvanced(page);
    await page.fill('#frames', '2000');
    await page.press('#frames', 'Enter');
    await page.locator('#progress').waitFor({ state: 'visible' });
    await page.waitForFunction(() => /pass \d+, steadiness error \d/.test(document.getElementById('progress-text').textContent));
    const shown = await page.locator('#progress-text').textContent();
    assert.match(shown, /^Computing the paths: pass \d+, steadiness error [0-9.e+-]+$/);
    await page.click('#cancel-solve');
    await page.locator('#progress').waitFor({ state: 'hidden' });
    assert.match(await statusText(page), /Computing stopped/);
    await settle(page);
    assert.deepEqual(await drawn(page), good, 'the paths drawn before stay');
    assert.equal(good.frames.length, 32);
    // Back to 30 frames: computed again, by the new workers.
    await page.fill('#frames', '31');
    await page.press('#frames', 'Enter');
    await settle(page);
    assert.equal((await drawn(page)).frames.length, 33);
    assert.ok(await drawnIsCurrent(page));
  }));

// Whether the progress shows depends on how long the computation ran, which the machine's load
// decides: each drag whose steadied paths were drawn within the delay of the edit must have shown
// none; a machine too busy for any of three drags to finish so soon cannot tell, and says so.
test('a computation shorter than the progress delay shows no progress', (t) =>
  runApp(session, {}, async ({ page }) => {
    let shown = false;
    await page.exposeFunction('progressShown', () => (shown = true));
    await page.evaluate(() => {
      const line = document.getElementById('progress');
      new MutationObserver(() => {
        if (!line.hidden) window.progressShown();
      }).observe(line, { attributes: true });
    });
    let quick = 0;
    for (let drag = 0; drag < 3 && quick === 0; ++drag) {
      shown = false;
      await dragEnd(page, [20, 20]);
      const drawnAfter = (await page.evaluate(() => window.sambaApp.stats().handledToFullDrawSamples)).at(-1);
      if (drawnAfter < PROGRESS_AFTER_MS) {
        assert.equal(shown, false, `paths drawn ${drawnAfter} ms after the edit, yet progress shown`);
        ++quick;
      }
    }
    if (quick === 0) t.skip(`the steadied paths took ${PROGRESS_AFTER_MS} ms or more on each of three drags on this machine`);
  }));
