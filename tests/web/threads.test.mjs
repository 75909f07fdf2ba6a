// SPDX-License-Identifier: MIT
// threads.test.mjs: the solver's passes share the cores where the page is cross-origin isolated (the
// server sends the headers, serve.mjs) and run on one thread where it is not (a plain static host),
// with the same bits. A person opens the 1000-drone example and the Advanced panel, and reads how
// the piece was solved; the same piece from both servers is the same choreography to the last bit.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, loadExample, openAdvanced, openApp, result, settle } from './harness.mjs';

let isolated;
let plain;
before(async () => {
  [isolated, plain] = await Promise.all([launch(), launch({ isolated: false })]);
});
after(() => Promise.all([isolated.close(), plain.close()]));

// Opens the app from a server, picks an example from the menu, opens the Advanced panel and gives
// back what the page tells and draws.
async function solveExample(session, example) {
  const { page, context, problems } = await openApp(session);
  try {
    await loadExample(page, example);
    await openAdvanced(page);
    await settle(page);
    const told = await page.locator('#stats').textContent();
    const { frames } = await result(page);
    const cores = await page.evaluate(() => navigator.hardwareConcurrency);
    const isolatedPage = await page.evaluate(() => crossOriginIsolated);
    assert.deepEqual(problems, []);
    return { told, frames, cores, isolatedPage };
  } finally {
    await context.close();
  }
}

test('the 1000-drone example solves on every core where the page is isolated, to the same bits as on one', { timeout: 300000 }, async () => {
  const shared = await solveExample(isolated, 'drone-show');
  const alone = await solveExample(plain, 'drone-show');
  assert.equal(shared.isolatedPage, true);
  assert.equal(alone.isolatedPage, false);
  const threads = Math.min(shared.cores, 4);
  if (threads > 1) assert.match(shared.told, new RegExp(`ms on ${threads} threads$`));
  assert.doesNotMatch(alone.told, /threads/);
  assert.match(alone.told, /^\d+ passes · error [\d.e+-]+ · [\d.]+ ms$/);
  assert.equal(shared.frames.length, alone.frames.length);
  assert.deepEqual(shared.frames, alone.frames);
});

test('a small piece solves on one thread, isolated or not, to the same bits', { timeout: 120000 }, async () => {
  const shared = await solveExample(isolated, 'line-to-circle');
  const alone = await solveExample(plain, 'line-to-circle');
  assert.doesNotMatch(shared.told, /threads/);
  assert.deepEqual(shared.frames, alone.frames);
});
