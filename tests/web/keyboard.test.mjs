// SPDX-License-Identifier: MIT
// The keyboard and screen readers: Space plays except where a control owns it, the stage takes the
// focus and its keys (select the next dancer, move it, name it, delete it), undo from a select,
// previous and next formation, the list of shortcuts, the focus after a delete, words a screen
// reader can say, and a table of every dancer's places.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { close, launch, loadExample, mouseDrag, nameField, openAdvanced, openFile, runApp, selection, settle, SIX, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);
const focused = (page) => page.evaluate(() => document.activeElement?.id || document.activeElement?.getAttribute('aria-label') || document.activeElement?.tagName);

test('Space on a focused button presses the button; elsewhere it plays and pauses', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1b');
    await page.locator('#add-dancer').focus();
    await page.keyboard.press('Space');
    await settle(page);
    assert.equal((await state(page)).start.length, 3, 'Space pressed Add dancer');
    assert.equal((await selection(page)).playing, false, 'and did not start playback');
    await page.locator('#stage').focus();
    await page.keyboard.press('Space');
    await page.waitForFunction(() => window.sambaApp.selection().time > 0.05);
    await page.keyboard.press('Space');
    assert.equal((await selection(page)).playing, false);
    assert.equal(await page.textContent('#play'), 'Play');
  }));

test('the stage takes the focus from Tab; N selects the next dancer, arrows move it (a held key is one step), Enter names it, Delete removes it', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.locator('#zoom-in').focus();
    // From the zoom buttons Tab goes on to the stage.
    await page.keyboard.press('Tab');
    assert.equal(await focused(page), 'stage');
    await page.keyboard.press('n');
    await page.keyboard.press('n');
    assert.deepEqual((await selection(page)).dancers, [1]);
    assert.match(await statusText(page), /Dancer 2 \(2 of 6\), at 250, 300 in the start/);
    await page.keyboard.press('Shift+N');
    assert.deepEqual((await selection(page)).dancers, [0]);
    // Three presses of a held arrow key, and one with Shift: one undo step.
    await page.keyboard.down('ArrowRight');
    await page.keyboard.down('ArrowRight');
    await page.keyboard.down('ArrowRight');
    await page.keyboard.up('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    await settle(page);
    assert.deepEqual((await state(page)).start[0], [165, 275]);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual((await state(page)).start[0], [165, 300], 'the Shift+ArrowUp press was its own step');
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual((await state(page)).start[0], [150, 300], 'the held key was one step');
    // Enter on the stage names the selected dancer.
    await page.locator('#stage').focus();
    await page.keyboard.press('Enter');
    assert.equal(await focused(page), 'Name of dancer 1');
    await page.keyboard.type('Ana');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal((await state(page)).dancers[0].name, 'Ana');
    // Delete on the stage removes the selected dancer; the focus stays on the stage.
    await page.locator('#stage').focus();
    await page.keyboard.press('n');
    await page.keyboard.press('Delete');
    await settle(page);
    assert.equal((await state(page)).start.length, 5);
    assert.equal(await focused(page), 'stage');
  }));

test('after the Delete button removes the selection the focus goes to the stage, not to the page', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.locator('#roster-list .mark').nth(3).click();
    await page.click('#delete');
    await settle(page);
    assert.equal((await state(page)).start.length, 5);
    assert.equal(await focused(page), 'stage');
  }));

test('Delete while a key formation is edited asks before removing a dancer from the whole piece', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    const before = await state(page);
    await page.locator('.keyframe').first().click();
    await mouseDrag(page, before.formations[0].at[2], [before.formations[0].at[2][0] + 10, before.formations[0].at[2][1]]);
    const moved = await state(page);
    await page.keyboard.press('Delete');
    await page.waitForSelector('#confirm-dialog[open]');
    assert.match(await page.textContent('#confirm-text'), /removes Dancer 3 from every formation of the piece, not only from formation 1/);
    await page.keyboard.press('Escape');
    await page.waitForSelector('#confirm-dialog', { state: 'hidden' });
    await settle(page);
    assert.deepEqual(await state(page), moved, 'Escape keeps the dancer');
    assert.equal(await focused(page), 'stage');
    await page.keyboard.press('Delete');
    await page.click('#confirm-remove');
    await settle(page);
    assert.equal((await state(page)).start.length, before.start.length - 1);
    assert.equal((await state(page)).formations[0].at.length, before.start.length - 1);
  }));

test('Ctrl+Z undoes while a select has the focus; in a name field it is the field’s own', () =>
  withApp({}, async ({ page }) => {
    const original = await state(page);
    await openAdvanced(page);
    await page.locator('#solver').focus();
    await page.selectOption('#solver', 'paper');
    await settle(page);
    assert.equal(await focused(page), 'solver');
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), original);
    await page.keyboard.press('Control+y');
    await settle(page);
    assert.equal((await state(page)).settings.solver, 'paper');
    await nameField(page, 0).click();
    await page.keyboard.type('Ana');
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.equal((await state(page)).settings.solver, 'paper', 'not the app’s undo');
  }));

test('left and right go to the previous and next formation; Page Up and Page Down too', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    assert.equal((await selection(page)).formation, 'start');
    await page.keyboard.press('ArrowRight');
    assert.equal((await selection(page)).formation, 0);
    assert.equal(await page.textContent('#editing'), 'Editing formation 1 (t = 0.50)');
    await page.keyboard.press('ArrowRight');
    assert.equal((await selection(page)).formation, 'end');
    await page.keyboard.press('PageUp');
    await page.keyboard.press('ArrowLeft');
    assert.equal((await selection(page)).formation, 'start');
    await page.click('#next-formation');
    assert.equal((await selection(page)).formation, 0);
  }));

test('? lists the shortcuts; Escape closes the list and the focus returns', () =>
  withApp({}, async ({ page }) => {
    await page.locator('#stage').focus();
    await page.keyboard.press('?');
    await page.waitForSelector('#keys-dialog[open]');
    const rows = await page.locator('#keys-table tr').allTextContents();
    for (const key of ['Space', 'Ctrl+A', 'Ctrl+C, Ctrl+V', 'N, Shift+N', 'Delete', '?']) assert.ok(rows.some((row) => row.startsWith(key)), key);
    await page.keyboard.press('Escape');
    await page.waitForSelector('#keys-dialog', { state: 'hidden' });
    assert.equal(await focused(page), 'stage');
    await page.click('#keys');
    await page.waitForSelector('#keys-dialog[open]');
  }));

test('words for screen readers: the time slider says the time and where it is, each control is named once', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    await page.locator('#time').fill('500');
    assert.equal(await page.getAttribute('#time', 'aria-valuetext'), 't = 0.50, at formation 1 (t = 0.50)');
    await page.locator('#time').fill('250');
    assert.equal(await page.getAttribute('#time', 'aria-valuetext'), 't = 0.25, between the start and formation 1 (t = 0.50)');
    await openAdvanced(page);
    assert.equal(await page.getByRole('combobox', { name: 'Motion', exact: true }).count(), 1);
    // No group around a control says the control's name again ("Motion Motion").
    const repeated = await page.evaluate(() =>
      [...document.querySelectorAll('fieldset')].filter((fieldset) => [...fieldset.querySelectorAll('label')].some((label) => label.textContent.trim().startsWith(fieldset.querySelector('legend')?.textContent.trim()))).length,
    );
    assert.equal(repeated, 0);
    assert.equal(await page.getByRole('application', { name: 'Stage' }).count(), 1);
  }));

test('a table for screen readers lists every dancer’s place in every formation, and follows the edits', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    const piece = await state(page);
    const table = page.locator('#places');
    assert.deepEqual(await table.locator('thead th').allTextContents(), ['Dancer', 'the start', 'formation 1 (t = 0.50)', 'the end']);
    assert.equal(await table.locator('tbody tr').count(), piece.start.length);
    const cells = await table.locator('tbody tr').first().locator('th, td').allTextContents();
    assert.deepEqual(cells, ['Dancer 1', ...[piece.start[0], piece.formations[0].at[0], piece.end[0]].map(([x, y]) => `${Math.round(x)}, ${Math.round(y)}`)]);
    await mouseDrag(page, piece.start[0], [piece.start[0][0] + 40, piece.start[0][1] - 30]);
    const moved = (await state(page)).start[0];
    // The table is brought up to date when the page is idle.
    await page.waitForFunction((text) => document.querySelector('#places tbody td').textContent === text, `${Math.round(moved[0])}, ${Math.round(moved[1])}`);
    assert.ok(close(moved[0], piece.start[0][0] + 40, 1));
  }));
