// SPDX-License-Identifier: MIT
// A large piece (150 dancers, whose whole computation takes longer than a frame): the paths follow a
// drag at once with SAMBA's first pass, and the steadied choreography replaces them once the drag
// stops, the very one the core computes for the piece.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp, settle, state, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const DANCERS = 150;
const start = Array.from({ length: DANCERS }, (_, i) => [60 + 680 * ((i % 15) / 14), 300 + 14 * Math.floor(i / 15)]);
const end = Array.from({ length: DANCERS }, (_, i) => {
  const angle = (2 * Math.PI * i) / DANCERS;
  return [400 + 200 * Math.cos(angle), 230 + 180 * Math.sin(angle)];
});

// The core's own answer for the piece as it stands, computed in the page by a solver of its own.
const coreFrames = (page) =>
  page.evaluate(async () => {
    const { createSolver } = await import('./solver/samba.js');
    const solver = await createSolver();
    return solver.solve(window.sambaApp.state()).frames;
  });

test('a drag of a large piece is drawn with the first pass at once; the steadied paths follow when it stops', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, { start, end }, 'large.json');
    const opened = await page.evaluate(() => window.sambaApp.result());
    assert.ok(opened.passes > 1, 'the opened piece is drawn steadied');
    assert.deepEqual(opened.frames, await coreFrames(page));
    const from = (await state(page)).end[40];
    const [x, y] = await toScreen(page, from);
    await page.mouse.move(x, y);
    await page.mouse.down();
    // While the pointer moves, the paths drawn are of the first pass (passes: 1); the whole
    // computation comes only where the drag pauses (on a slow machine a move can take that long).
    const passesDrawn = [];
    for (let step = 1; step <= 30; ++step) {
      await page.mouse.move(x + 2 * step, y + step);
      passesDrawn.push(await page.evaluate(() => window.sambaApp.stats().passes));
    }
    assert.ok(passesDrawn.filter((passes) => passes === 1).length >= 10, `passes drawn: ${passesDrawn}`);
    await page.mouse.up();
    await settle(page);
    const steadied = await page.evaluate(() => window.sambaApp.result());
    assert.ok(steadied.passes > 1);
    assert.deepEqual(steadied.frames, await coreFrames(page), 'the core’s steadied choreography, bit for bit');
  }));
