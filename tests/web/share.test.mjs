// SPDX-License-Identifier: MIT
// Sharing and keeping work: "Copy link" carries the whole choreography bit for bit to another
// browser, the address follows every edit (reload keeps it, back and forward step through edits),
// and the JSON file can be saved and opened again.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { launch, loadExample, mouseDrag, nameField, openAdvanced, runApp, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

test('Copy link puts the whole choreography in the address; another browser opens it bit for bit', async () => {
  let shared;
  let original;
  await withApp({ contextOptions: { permissions: ['clipboard-read', 'clipboard-write'] } }, async ({ page }) => {
    // Positions from a drag are arbitrary doubles; names and a link are part of the choreography.
    const first = await state(page);
    await mouseDrag(page, first.end[2], [first.end[2][0] + 33.3, first.end[2][1] - 17.7]);
    const [x, y] = await page.evaluate((p) => window.sambaApp.toScreen(p), (await state(page)).start[0]);
    await page.mouse.click(x, y);
    await page.fill('#roster-list .dancer:nth-child(1) .name', 'Ana “the first” ✓');
    await page.press('#roster-list .dancer:nth-child(1) .name', 'Enter');
    await openAdvanced(page);
    await page.locator('#radius').fill('173');
    await settle(page);
    await page.click('#share');
    await page.waitForFunction(() => /copied/.test(document.getElementById('status').textContent));
    shared = await page.evaluate(() => navigator.clipboard.readText());
    original = await state(page);
    assert.equal(original.dancers[0].name, 'Ana “the first” ✓');
    assert.equal(original.settings.radius, 173);
  });
  const fragment = new URL(shared).hash;
  assert.match(fragment, /^#c=[A-Za-z0-9_-]+$/);
  await withApp({ fragment }, async ({ page }) => {
    const opened = await state(page);
    assert.deepEqual(opened, original);
    // deepEqual compares numbers with Object.is; the text form shows the bits survived as well.
    assert.equal(JSON.stringify(opened), JSON.stringify(original));
  });
});

test('numbers that need all 17 digits survive a link exactly', () => {
  const start = [[0.1 + 0.2, 1 / 3], [Math.PI * 100, 2 ** -40], [799.9999999999999, 123.45678901234567]];
  const end = start.map(([x, y]) => [y * 2, x / 7]);
  return withApp({ fragment: fragmentOf(JSON.stringify({ start, end, dancers: [{ name: 'a', color: '#abc' }, { name: 'b', color: '' }, { name: 'c', color: '' }] })) }, async ({ page }) => {
    const opened = await state(page);
    assert.deepEqual(opened.start, start);
    assert.deepEqual(opened.end, end);
    assert.equal(opened.dancers[0].color, '#abc');
    assert.deepEqual(opened.links, [[0, 1], [1, 2]], 'the default chain of links');
  });
});

test('the address follows every edit without adding history entries: reload keeps the work, Back leaves the page', () =>
  withApp({}, async ({ page }) => {
    // A page before the app, to go back to.
    const before = 'data:text/html,<link rel="icon" href="data:,"><title>before</title>';
    await page.goto(before);
    await page.goto(session.url);
    await settle(page);
    const entries = await page.evaluate(() => window.history.length);
    await openAdvanced(page);
    for (const frames of ['20', '25']) {
      await page.locator('#frames').fill(frames);
      await page.locator('#frames').dispatchEvent('change');
      await settle(page);
    }
    const first = await state(page);
    await mouseDrag(page, first.start[5], [first.start[5][0] + 20, first.start[5][1] + 25]);
    const last = await state(page);
    assert.equal(await page.evaluate(() => window.history.length), entries, 'edits add no history entries');

    // Undo is the app's own: it steps back through the edits, and the address follows it.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.notDeepEqual(await state(page), last);
    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    assert.deepEqual(await state(page), last);
    assert.equal(await page.evaluate(() => window.history.length), entries);

    await page.reload();
    await settle(page);
    assert.deepEqual(await state(page), last, 'reload keeps the last edit');

    // One Back leaves the page, however many edits; Forward comes back to the last of them.
    await page.goBack();
    assert.equal(page.url(), before);
    await page.goForward();
    await settle(page);
    assert.deepEqual(await state(page), last);
  }));

test('save downloads the JSON file; open reads it back', () =>
  withApp({}, async ({ page }) => {
    await openAdvanced(page);
    await page.locator('#frames').fill('17');
    await page.locator('#frames').dispatchEvent('change');
    await settle(page);
    const saved = await state(page);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
    assert.match(download.suggestedFilename(), /\.json$/);
    const text = await readFile(await download.path(), 'utf8');
    assert.deepEqual(JSON.parse(text), saved);

    await page.selectOption('#example', 'figure-7');
    await settle(page);
    assert.notDeepEqual(await state(page), saved);
    await page.setInputFiles('#open-file', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => /Opened mine\.json/.test(document.getElementById('status').textContent));
    await settle(page);
    assert.deepEqual(await state(page), saved);
  }));

// A long link (the 1000-drone example's is 25.6 KB) is not written into the address bar after every
// edit (address.js): the address names the tab, whose session storage keeps the link; a reload of
// the tab keeps the work, and Copy link copies (and writes into the address bar) the whole link,
// which another browser opens bit for bit.
test('a piece with a long link: the address names the tab, reload keeps the work, Copy link holds the whole piece', { timeout: 300000 }, async () => {
  let shared;
  let edited;
  await withApp({ contextOptions: { permissions: ['clipboard-read', 'clipboard-write'] } }, async ({ page }) => {
    await loadExample(page, 'drone-show');
    assert.equal(await page.evaluate(() => location.hash), '#in-this-tab');
    const entries = await page.evaluate(() => window.history.length);
    await nameField(page, 0).fill('Lead drone');
    await nameField(page, 0).press('Enter');
    await settle(page);
    edited = await state(page);
    assert.equal(edited.dancers[0].name, 'Lead drone');
    assert.equal(await page.evaluate(() => location.hash), '#in-this-tab');
    assert.equal(await page.evaluate(() => window.history.length), entries, 'edits add no history entries');
    await page.reload();
    await settle(page);
    assert.deepEqual(await state(page), edited, 'reload keeps the last edit');
    await page.click('#share');
    await page.waitForFunction(() => /copied/.test(document.getElementById('status').textContent));
    shared = await page.evaluate(() => navigator.clipboard.readText());
    assert.equal(await page.evaluate(() => location.href), shared, 'the address holds the link copied');
  });
  const fragment = new URL(shared).hash;
  assert.match(fragment, /^#c=[A-Za-z0-9_-]+$/);
  assert.ok(fragment.length > 4096, `${fragment.length} characters`);
  await withApp({ fragment }, async ({ page }) => {
    assert.equal(JSON.stringify(await state(page)), JSON.stringify(edited));
  });
});

test('an address that names a tab which keeps no piece shows an example and says why', () =>
  withApp({ fragment: '#in-this-tab' }, async ({ page }) => {
    assert.match(await statusText(page), /kept in the browser tab it was made in, and this tab holds none/);
    assert.equal((await state(page)).start.length, 20, 'the default example');
  }));

// Without session storage (a browser that refuses it), the long link goes into the address bar.
test('a long link goes into the address bar where the tab cannot keep it', { timeout: 300000 }, () =>
  withApp({ initScript: () => Object.defineProperty(window, 'sessionStorage', { get: () => { throw new DOMException('refused', 'SecurityError'); } }) }, async ({ page }) => {
    await loadExample(page, 'drone-show');
    const fragment = await page.evaluate(() => location.hash);
    assert.match(fragment, /^#c=/);
    assert.ok(fragment.length > 4096);
  }));
