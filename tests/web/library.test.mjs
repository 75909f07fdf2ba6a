// SPDX-License-Identifier: MIT
// library.test.mjs: a named piece you can keep. Its title is typed in, travels in the file and the
// link and names every export; a title with control characters is refused and one over 200
// characters cut, with a message. The last pieces are kept in the browser (Your pieces…: open,
// rename, delete), so that a reload after a damaged link gives the piece back; an entry that cannot
// be read is listed as damaged.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { SIX, launch, openFile, runApp, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: download.suggestedFilename(), text: await readFile(await download.path(), 'utf8') };
}

async function typeTitle(page, title) {
  await page.fill('#title', title);
  await page.press('#title', 'Enter');
  await settle(page);
}

const linkOf = (page) =>
  page.evaluate(async () => {
    await window.sambaApp.settled();
    return location.hash;
  });

// Finding 4: every piece read "Shared piece" after a reload or a link, and its files disagreed.
test('a title typed in names the file, the pictures and the CSV, and travels in the link', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await typeTitle(page, 'Spring show: finale');
    assert.equal((await state(page)).title, 'Spring show: finale');
    assert.equal(await statusText(page), 'The piece is called “Spring show: finale”: its files and link carry the name.');
    // One undo step.
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.equal(await page.inputValue('#title'), 'six');
    assert.match(await statusText(page), /^Undid: titled the piece “Spring show: finale”/);
    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    const saved = await downloadOf(page, '#save');
    assert.equal(saved.name, 'spring-show-finale.samba.json');
    assert.equal(JSON.parse(saved.text).title, 'Spring show: finale');
    assert.equal((await downloadOf(page, '#export-csv')).name, 'spring-show-finale-places.csv');
    assert.equal((await downloadOf(page, '#export-svg')).name, 'spring-show-finale.svg');
    assert.equal((await downloadOf(page, '#export-png')).name, 'spring-show-finale.png');
    // The link opens the piece with its title, in a fresh browser with nothing kept.
    const link = await linkOf(page);
    const other = await session.browser.newContext();
    const opened = await other.newPage();
    await opened.goto(session.url + link);
    await settle(opened);
    assert.equal(await opened.inputValue('#title'), 'Spring show: finale');
    await other.close();
    // A reload keeps it too.
    await page.reload();
    await settle(page);
    assert.equal(await page.inputValue('#title'), 'Spring show: finale');
  }));

test('a title with a control character is refused, one over 200 characters cut, each with a message', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await typeTitle(page, 'Kept');
    // A pasted tab (typing cannot make one).
    await page.locator('#title').evaluate((input) => {
      input.value = 'Bad\ttitle';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    assert.equal(await statusText(page), 'That title cannot be used: cannot hold control characters (such as tabs or line breaks). The piece keeps its title.');
    assert.equal((await state(page)).title, 'Kept');
    assert.equal(await page.inputValue('#title'), 'Kept');
    await typeTitle(page, 'é'.repeat(250));
    assert.equal((await state(page)).title, 'é'.repeat(200));
    assert.equal(await statusText(page), 'The title was cut to its first 200 characters: a title has at most 200.');
    // A file whose title breaks the rules is refused, in words, and the piece kept.
    const before = await state(page);
    await page.setInputFiles('#open-file', { name: 'long.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ ...SIX, title: 'x'.repeat(201) })) });
    await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('This file cannot be opened'));
    assert.equal(await statusText(page), 'This file cannot be opened: its title is too long (at most 200 characters). Your piece is unchanged.');
    assert.deepEqual(await state(page), before);
  }));

// Finding 5: the message said the piece was kept, and a reload showed the default example.
test('after a damaged link, a reload gives back the piece being worked on', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await typeTitle(page, 'Rehearsal');
    const piece = await state(page);
    await linkOf(page);
    await page.evaluate(() => {
      location.hash = '#c=this-link-is-damaged';
    });
    await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('This link cannot be opened'));
    assert.deepEqual(await state(page), piece, 'the piece in hand is kept');
    await page.reload();
    await settle(page);
    assert.deepEqual(await state(page), piece, 'and comes back after a reload');
    assert.match(await statusText(page), /^This link cannot be opened: .*Showing your last piece, “Rehearsal”, kept in this browser, instead/);
    // A fresh visit with no link opens the last piece too.
    await page.goto(session.url);
    await settle(page);
    assert.deepEqual(await state(page), piece);
  }));

test('Your pieces… lists the pieces kept, opens, renames and deletes one, and lists a damaged one as damaged', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'first.json');
    await linkOf(page);
    await openFile(page, { ...SIX, start: SIX.end, end: SIX.start }, 'second.json');
    await linkOf(page);
    // Something not a piece stored under the library's name (another version, a bad extension).
    await page.evaluate(() => localStorage.setItem('samba-studio-piece:broken', '{"format": "samba-library", "title": 5'));
    await page.click('#library');
    const items = page.locator('#library-list li');
    assert.equal(await items.count(), 3);
    const titles = await page.locator('#library-list .kept-title').evaluateAll((inputs) => inputs.map((input) => input.value));
    assert.deepEqual(titles, ['second', 'first'], 'the last kept first');
    assert.match(await items.nth(0).textContent(), /6 dancers, kept .* \(open now\)/);
    assert.equal(await items.nth(2).locator('.what').textContent(), 'A damaged piece: its stored text is not readable. It cannot be opened.');
    // Rename the first piece, open it.
    await items.nth(1).locator('.kept-title').fill('First run');
    await items.nth(1).locator('.kept-title').press('Enter');
    await items.nth(1).getByRole('button', { name: 'Open “First run”' }).click();
    // The kept piece is read in the reader's worker before it opens: settled() only waits for
    // computations asked for, so the status says when it is open.
    await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('Opened “First run”'));
    await settle(page);
    assert.equal(await page.isVisible('#library-dialog'), false);
    assert.deepEqual((await state(page)).start, SIX.start);
    assert.equal(await page.inputValue('#title'), 'First run');
    assert.equal(await statusText(page), 'Opened “First run”, kept in this browser.');
    // Delete the damaged one and the second.
    await page.click('#library');
    await page.getByRole('button', { name: 'Delete the damaged piece' }).click();
    await page.getByRole('button', { name: 'Delete “second” from this browser' }).click();
    assert.deepEqual(await page.locator('#library-list .kept-title').evaluateAll((inputs) => inputs.map((input) => input.value)), ['First run']);
    assert.equal(await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('samba-studio-piece:')).length), 1);
    await page.keyboard.press('Escape');
  }));
