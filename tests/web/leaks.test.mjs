// SPDX-License-Identifier: MIT
// No leaks: 10,000 edits (arrow keys held on a selected dancer, each press a new piece computed)
// leave the solver module's WebAssembly memory and the JS values it holds as they were after a
// thousand, and the page's JS heap (after a garbage collection) grown by less than HEAP_BOUND_BYTES.
// With SAMBA_TEST_SIZE=reduced (build-scripts/test.sh without --full) 3,000 edits: any growth of the
// module's memory or handles still fails, and the heap's bound lets through a leak of up to 520
// bytes an edit (116 at full size).
// The bindings hand out no Embind class instance, only plain JS values, so nothing is left to delete;
// the handles they hold while a call runs are counted after each solve.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openApp, settle } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const EDITS = process.env.SAMBA_TEST_SIZE === 'reduced' ? 3000 : 10000;
const WARM_UP = 1000;
// The undo history gains one entry per held key (200 here), a few hundred bytes each.
const HEAP_BOUND_BYTES = 1024 * 1024;

// Holds an arrow key on the stage for `presses` presses, then lets it go, as a user does; waits for
// each press's answer only as long as the page's thread takes to hear it.
function holdArrow(page, key, presses) {
  return page.evaluate(
    async ([arrow, count]) => {
      const stage = document.getElementById('stage');
      const channel = new MessageChannel();
      const tick = () => new Promise((resolve) => {
        channel.port1.onmessage = resolve;
        channel.port2.postMessage(0);
      });
      for (let i = 0; i < count; ++i) {
        stage.dispatchEvent(new KeyboardEvent('keydown', { key: arrow, bubbles: true, cancelable: true, repeat: i > 0 }));
        await tick();
      }
      stage.dispatchEvent(new KeyboardEvent('keyup', { key: arrow, bubbles: true }));
      await window.sambaApp.settled();
    },
    [key, presses],
  );
}

async function measure(page, cdp) {
  await settle(page);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  return { heap: usedSize, solver: await page.evaluate(() => window.sambaApp.solverMemory()) };
}

test(`${EDITS.toLocaleString('en')} edits leak no WebAssembly memory, no module handle and under 1 MiB of JS heap`, async () => {
  const app = await openApp(session);
  const { page } = app;
  try {
    const cdp = await page.context().newCDPSession(page);
    await page.focus('#stage');
    await page.keyboard.press('n');
    const edits = async (count) => {
      for (let done = 0; done < count; done += 100) {
        await holdArrow(page, 'ArrowRight', 50);
        await holdArrow(page, 'ArrowLeft', 50);
      }
    };
    const piece = () => page.evaluate(() => JSON.stringify(window.sambaApp.state()));
    const before = await piece();
    await holdArrow(page, 'ArrowRight', 50);
    assert.notEqual(await piece(), before, 'the presses move the dancer');
    await holdArrow(page, 'ArrowLeft', 50);
    assert.equal(await piece(), before, 'and back');
    await edits(WARM_UP - 100);
    const warm = await measure(page, cdp);
    const solvesBefore = await page.evaluate(() => window.sambaApp.stats().editsDrawn);
    await edits(EDITS - WARM_UP);
    const end = await measure(page, cdp);
    const solves = (await page.evaluate(() => window.sambaApp.stats().editsDrawn)) - solvesBefore;
    console.log(`after ${WARM_UP} edits: ${JSON.stringify(warm)}; after ${EDITS}: ${JSON.stringify(end)}; paths drawn in between: ${solves}`);
    assert.equal(await piece(), before);
    assert.ok(solves > 100, 'the solver computed edits all along');
    assert.equal(end.solver.bytes, warm.solver.bytes, 'the WebAssembly memory did not grow');
    assert.equal(end.solver.handles, warm.solver.handles, 'the module holds no more JS values');
    assert.ok(end.heap - warm.heap < HEAP_BOUND_BYTES, `the JS heap grew by ${end.heap - warm.heap} bytes`);
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
});
