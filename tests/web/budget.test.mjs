// SPDX-License-Identifier: MIT
// Limits before allocation: a link or file is measured by the core's cost (memory, pairs weighed)
// before anything of its solve is allocated. The largest dance a link can hold is refused with a
// message, without blocking the page; one over the page's budget is opened only when the user
// confirms it in a dialog, and its computation can then be cancelled.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { launch, openApp, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// n dancers at random places of a square (a fixed sequence), at 0.1 units.
function crowd(n, side, seed) {
  let s = seed;
  const next = () => (s = (s * 16807) % 2147483647) / 2147483647;
  return Array.from({ length: n }, () => [Math.round(next() * side * 10) / 10, Math.round(next() * side * 10) / 10]);
}

// Records every task of the page's thread longer than 50 ms, and when the status line first
// changed after a paste.
function recordLongTasks() {
  window.longTasks = [];
  addEventListener('DOMContentLoaded', () =>
    new MutationObserver(() => (window.toldAt ??= performance.now())).observe(document.getElementById('status'), { childList: true, characterData: true, subtree: true }),
  );
  new PerformanceObserver((list) => list.getEntries().forEach((entry) => window.longTasks.push(entry))).observe({ type: 'longtask', buffered: true });
}
// The longest task that began after the link was pasted: Chromium's own handling of a long address
// (a 160 KB fragment takes it 0.3 to 1 s on this machine) is not the page's doing.
const longestTask = (page) => page.evaluate(() => Math.max(0, ...window.longTasks.filter(({ startTime }) => startTime >= window.pastedAt).map(({ duration }) => duration)));
const clearLongTasks = (page) => page.evaluate(() => (window.longTasks = []));

// Pastes a link into the address bar of the open page; the page hears of it in a later task.
const pasteLink = (page, fragment) =>
  page.evaluate((hash) => {
    location.hash = hash;
    window.pastedAt = performance.now();
    window.toldAt = undefined;
  }, fragment);

// Reading the largest dance takes the core seconds (in WebAssembly, on this shared machine): done on
// the page's thread it would block the page the whole time. The page must stay free for all but
// short tasks while it is read; "short" is relative, since the machine's load stretches every task.
test('the largest dance a link can hold is refused with a message, and the page never blocks', async () => {
  const largest = { start: crowd(10000, 8000, 1), end: crowd(10000, 8000, 2), settings: { frames: 2000 } };
  const fragment = fragmentOf(JSON.stringify(largest));
  const app = await openApp(session, { initScript: recordLongTasks });
  const { page } = app;
  try {
    const kept = await state(page);
    await clearLongTasks(page);
    await pasteLink(page, fragment);
    await page.waitForFunction(() => document.getElementById('status').classList.contains('problem'), null, { timeout: 60000 });
    assert.match(await statusText(page), /^This link cannot be opened: it is too large to compute here: solving it takes about [\d,]+ MiB of memory and [\d,]+ s, more memory than the solver can have \(2,048 MiB\)\. Your piece is kept/);
    assert.deepEqual(await state(page), kept);
    const longest = await longestTask(page);
    const reading = await page.evaluate(() => window.toldAt - window.pastedAt);
    assert.ok(longest < reading / 4, `the page's thread was busy for ${longest} ms at once, while the link took ${reading} ms to be refused`);
    // Opened as the first page of a visit, the same.
    const fresh = await openApp(session, { fragment });
    try {
      assert.match(await statusText(fresh.page), /This link cannot be opened: it is too large to compute here/);
      assert.equal((await state(fresh.page)).start.length < 100, true, 'an example is shown instead');
    } finally {
      await fresh.context.close();
    }
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
});

test('a dance over the budget is opened only when the user confirms it; its computation can be cancelled', async () => {
  const large = { start: crowd(3000, 1200, 3), end: crowd(3000, 1200, 4) };
  const fragment = fragmentOf(JSON.stringify(large));
  const app = await openApp(session, { initScript: recordLongTasks });
  const { page } = app;
  try {
    const kept = await state(page);
    await pasteLink(page, fragment);
    const dialog = page.locator('#cost-dialog');
    await dialog.waitFor({ state: 'visible' });
    assert.match(await page.locator('#cost-text').textContent(), /^This piece is large: solving it takes about [\d,]+ MiB of memory and [\d,]+ s\./);
    // The focus is on "Don't open": Enter declines.
    await page.keyboard.press('Enter');
    await dialog.waitFor({ state: 'hidden' });
    assert.match(await statusText(page), /The piece in the link was not opened: your piece is kept/);
    assert.deepEqual(await state(page), kept);
    // Pasted again and confirmed: opened, computed with its progress shown, and cancelled.
    await pasteLink(page, '');
    await pasteLink(page, fragment);
    await dialog.waitFor({ state: 'visible' });
    await clearLongTasks(page);
    await page.click('#cost-open');
    await page.waitForFunction(() => window.sambaApp.state().start.length === 3000);
    await page.locator('#progress').waitFor({ state: 'visible' });
    await page.click('#cancel-solve');
    await page.locator('#progress').waitFor({ state: 'hidden' });
    assert.match(await statusText(page), /Computing stopped/);
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
});
