// SPDX-License-Identifier: MIT
// The roster, as a new user meets it: naming dancers goes to the dancer whose field is typed in,
// however the field is left (Enter, Tab, a click on another dancer or on the empty stage); a blank
// piece from New; dancers added where nobody stands, removed from their row; sections.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { clickEmptyStage, close, launch, loadExample, nameField, openFile, runApp, selection, settle, SIX, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);
const names = async (page) => (await state(page)).dancers.map(({ name }) => name);

test('a name goes to the dancer it was typed for, whether the field is left by a click on another dancer, Enter or the empty stage', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    const piece = await state(page);
    // Select dancer 1 on the stage, name it from the keyboard (Enter on the stage), click dancer 2.
    await page.mouse.click(...(await toScreen(page, piece.start[0])));
    await page.keyboard.press('Enter');
    await page.keyboard.type('Ana');
    await page.mouse.click(...(await toScreen(page, piece.start[1])));
    await settle(page);
    assert.deepEqual((await names(page)).slice(0, 2), ['Ana', ''], 'Ana is dancer 1, dancer 2 is still unnamed');
    assert.deepEqual((await selection(page)).dancers, [1]);
    // Dancer 2 is selected: Enter names it, and the field holds its own (empty) name, not Ana's.
    await page.keyboard.press('Enter');
    assert.equal(await nameField(page, 1).inputValue(), '');
    await page.keyboard.type('Ben');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.deepEqual((await names(page)).slice(0, 3), ['Ana', 'Ben', ''], 'no "AnaBen"');
    // Enter went on to dancer 3's field: type and click the empty stage.
    await page.keyboard.type('Cleo');
    await clickEmptyStage(page);
    await settle(page);
    assert.deepEqual((await names(page)).slice(0, 4), ['Ana', 'Ben', 'Cleo', '']);
    // Each name is one undo step.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual((await names(page)).slice(0, 3), ['Ana', 'Ben', '']);
  }));

test('with nothing selected, every field of the roster belongs to a dancer: typed names are kept', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1d');
    assert.deepEqual((await selection(page)).dancers, []);
    assert.equal(await page.locator('#roster-list .name').count(), 3);
    for (let i = 0; i < 3; ++i) assert.equal(await nameField(page, i).getAttribute('aria-label'), `Name of dancer ${i + 1}`);
    await nameField(page, 2).click();
    await page.keyboard.type('Dee');
    await page.keyboard.press('Tab');
    await settle(page);
    assert.deepEqual(await names(page), ['', '', 'Dee']);
    // Shown on the stage and in the roster: the mark's label is its initials now.
    assert.equal(await page.locator('#roster-list .mark').nth(2).textContent(), 'De');
    assert.equal(await page.locator('#roster-list .mark').nth(0).textContent(), '1');
  }));

test('Escape takes back what was typed; an input method\'s Enter is its own; a name that breaks the rules is refused with a message and nothing is lost', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1b');
    await nameField(page, 0).fill('Ana');
    await nameField(page, 0).press('Enter');
    await settle(page);
    await nameField(page, 0).fill('Anna');
    await nameField(page, 0).press('Escape');
    assert.equal(await nameField(page, 0).inputValue(), 'Ana');
    // Enter and Escape that end an input method's composition are the method's (as Chromium and
    // Firefox send them, and Safari's Enter after the composition's end, keyCode 229): the field
    // keeps its focus and its typing, and the name is saved by the Enter after.
    await nameField(page, 0).fill('アナ');
    for (const key of ['Enter', 'Escape'])
      await nameField(page, 0).dispatchEvent('keydown', { key, isComposing: true, bubbles: true, cancelable: true });
    await nameField(page, 0).dispatchEvent('keydown', { key: 'Enter', keyCode: 229, bubbles: true, cancelable: true });
    assert.equal(await nameField(page, 0).inputValue(), 'アナ');
    assert.equal(await nameField(page, 0).evaluate((input) => input === document.activeElement), true);
    await nameField(page, 0).press('Enter');
    await settle(page);
    assert.deepEqual(await names(page), ['アナ', '']);
    // A pasted name with a control character (typing cannot make one).
    await nameField(page, 1).evaluate((input) => {
      input.value = 'Ben\u0007';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await settle(page);
    assert.match(await statusText(page), /cannot be used: cannot hold control characters/);
    assert.equal(await nameField(page, 1).inputValue(), '', 'the field shows the name kept');
    assert.deepEqual(await names(page), ['アナ', '']);
    // The field takes at most 100 characters.
    await nameField(page, 1).fill('x'.repeat(150));
    assert.equal((await nameField(page, 1).inputValue()).length, 100);
  }));

test('New with a title pasted too long says so and keeps it whole; shortened, it makes the piece', () =>
  withApp({}, async ({ page }) => {
    const old = await state(page);
    await page.click('#new');
    await page.locator('#new-title').focus();
    await page.keyboard.insertText('A'.repeat(250));
    assert.equal((await page.inputValue('#new-title')).length, 250);
    assert.match(await page.textContent('#new-fit'), /^That title cannot be used: it .*200/);
    await page.keyboard.press('Enter');
    assert.equal(await page.locator('#new-dialog').isVisible(), true, 'the dialog stays open');
    assert.deepEqual(await state(page), old);
    await page.fill('#new-title', 'Spring show');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal(await page.inputValue('#title'), 'Spring show');
  }));

test('New makes a blank piece of the chosen size and arrangements; Undo brings the old piece back', () =>
  withApp({}, async ({ page }) => {
    const old = await state(page);
    await page.click('#new');
    await page.fill('#new-count', '6');
    await page.selectOption('#new-start', 'line');
    await page.selectOption('#new-end', 'circle');
    await page.click('#new-create');
    await settle(page);
    const piece = await state(page);
    assert.equal(piece.start.length, 6);
    assert.ok(piece.start.every(([, y]) => y === piece.start[0][1]), 'a line at the start');
    const center = [0, 1].map((axis) => piece.end.reduce((sum, point) => sum + point[axis], 0) / 6);
    const radii = piece.end.map(([x, y]) => Math.hypot(x - center[0], y - center[1]));
    // Its places are kept to a millionth of a unit (state.js engineNeutral).
    assert.ok(radii.every((r) => close(r, radii[0], 2e-6)), 'a circle at the end');
    assert.deepEqual(piece.dancers, Array.from({ length: 6 }, () => ({ name: '', color: '' })));
    assert.equal(await page.inputValue('#title'), '');
    assert.match(await statusText(page), /New piece: 6 dancers from a line to a circle/);
    assert.equal((await page.evaluate(() => window.sambaApp.result())).frames[0].length, 6);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), old);

    // Cancel (or Escape) makes nothing.
    await page.click('#new');
    await page.keyboard.press('Escape');
    await settle(page);
    assert.deepEqual(await state(page), old);
    await page.click('#new');
    await page.click('#new-dialog button[value=cancel]');
    await settle(page);
    assert.deepEqual(await state(page), old);

    // Enter in a field creates, as Create does (the form's first button is Cancel).
    await page.click('#new');
    await page.keyboard.press('Control+a');
    await page.keyboard.type('12');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal((await state(page)).start.length, 12);
    assert.equal(await page.isVisible('#new-dialog'), false);
  }));

test('Add dancer puts each new dancer where nobody stands, in every formation; × removes one and the focus moves on', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    const before = await state(page);
    for (let k = 0; k < 5; ++k) await page.click('#add-dancer');
    await settle(page);
    const after = await state(page);
    assert.equal(after.start.length, before.start.length + 5);
    const everyPlace = (piece, i) => [piece.start[i], piece.end[i], ...piece.formations.map(({ at }) => at[i])];
    for (let i = before.start.length; i < after.start.length; ++i) {
      const [place, ...others] = everyPlace(after, i);
      others.forEach((other) => assert.deepEqual(other, place, 'the same place in every formation'));
      for (let j = 0; j < after.start.length; ++j) {
        if (j === i) continue;
        for (const point of everyPlace(after, j)) assert.ok(Math.hypot(point[0] - place[0], point[1] - place[1]) >= 30, `new dancer ${i} is clear of dancer ${j}`);
      }
    }
    assert.equal(await page.locator('#roster-list .dancer').count(), after.start.length);

    await nameField(page, 2).fill('Cleo');
    await nameField(page, 2).press('Tab');
    await page.locator('#roster-list .remove').nth(1).click();
    await settle(page);
    const removed = await state(page);
    assert.equal(removed.start.length, after.start.length - 1);
    assert.equal(removed.dancers[1].name, 'Cleo', 'the second dancer went, the third took its place');
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Remove Cleo from the piece', 'the focus is on the row that took its place');
    assert.match(await statusText(page), /Removed Dancer 2 from the piece/);
  }));

// Past a hundred dancers only the rows in view exist (roster.js), each telling its dancer's place
// in the list: scrolling shows the others; Enter in a name goes on to dancers whose rows were not
// there, and Tab on from the last row shown; a row removed or a dancer added keeps the rows in the
// dancers' order.
test('a piece of more than a hundred dancers shows the rows in view, and the keyboard goes through them all', { timeout: 120000 }, () =>
  withApp({}, async ({ page }) => {
    const n = 150;
    const grid = (dx) => Array.from({ length: n }, (_, i) => [40 + dx + 60 * (i % 15), 40 + 45 * Math.floor(i / 15)]);
    const dancers = Array.from({ length: n }, (_, i) => ({ name: i === n - 1 ? 'Last' : '' }));
    await openFile(page, { start: grid(0), end: grid(20), dancers, settings: { motion: 'linear' } }, 'many.json');
    const shownRows = () =>
      page.evaluate(() => [...document.querySelectorAll('#roster-list .dancer')].map((row) => ({ at: Number(row.getAttribute('aria-posinset')), of: Number(row.getAttribute('aria-setsize')), name: row.querySelector('.name').value || row.querySelector('.name').placeholder })));
    const first = await shownRows();
    assert.ok(first.length >= 5 && first.length < 60, `${first.length} rows exist`);
    assert.deepEqual(first.map(({ at }) => at), first.map((_, k) => k + 1), 'the first rows, in order');
    assert.ok(first.every(({ of }) => of === n));
    assert.equal(await page.textContent('#roster-heading'), `Dancers (${n})`);

    // Scrolled to the end: the last rows, the last one named.
    await page.locator('#roster-list').evaluate((list) => list.scrollTo(0, list.scrollHeight));
    await page.waitForFunction((count) => [...document.querySelectorAll('#roster-list .dancer')].at(-1)?.getAttribute('aria-posinset') === String(count), n);
    const end = await shownRows();
    assert.deepEqual(end.at(-1), { at: n, of: n, name: 'Last' });
    assert.deepEqual(end.map(({ at }) => at), end.map((_, k) => n - end.length + 1 + k));
    await page.getByRole('button', { name: 'Remove Last from the piece' }).focus();
    const beforeLast = await page.getByRole('button', { name: `Remove Dancer ${n - 1} from the piece` });
    await beforeLast.click();
    await settle(page);
    assert.equal((await state(page)).start.length, n - 1);
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Remove Last from the piece', 'the focus is on the row that took its place');
    await page.getByRole('button', { name: 'Add dancer' }).click();
    await settle(page);
    await page.locator('#roster-list').evaluate((list) => list.scrollTo(0, list.scrollHeight));
    await page.waitForFunction((count) => [...document.querySelectorAll('#roster-list .dancer')].at(-1)?.getAttribute('aria-posinset') === String(count), n);
    assert.deepEqual((await shownRows()).slice(-2).map(({ name }) => name), ['Last', `Dancer ${n}`]);

    // Back at the top, Enter in dancer 1's name goes on dancer by dancer, past the rows there were.
    await page.locator('#roster-list').evaluate((list) => list.scrollTo(0, 0));
    await page.waitForFunction(() => document.querySelector('#roster-list .dancer')?.getAttribute('aria-posinset') === '1');
    await nameField(page, 0).click();
    for (let k = 0; k < 70; ++k) await page.keyboard.press('Enter');
    await page.keyboard.type('Seventy-one');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal((await state(page)).dancers[70].name, 'Seventy-one');
    // Tab from the last control of the last row there is goes on to the next dancer's row.
    const lastShown = (await shownRows()).at(-1);
    await page.locator('#roster-list .dancer').last().locator('.remove').focus();
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.closest('.dancer')?.getAttribute('aria-posinset')), String(lastShown.at + 1));
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), `${lastShown.at + 1}: select Dancer ${lastShown.at + 1}`);
  }));

test('sections: a colour of their own for the selected dancers, selected together from the roster', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.locator('#roster-list .mark').nth(1).click();
    await page.locator('#roster-list .mark').nth(3).click({ modifiers: ['Shift'] });
    assert.deepEqual((await selection(page)).dancers, [1, 3]);
    await page.click('#make-section');
    await settle(page);
    const { dancers } = await state(page);
    assert.ok(dancers[1].color && dancers[1].color === dancers[3].color, 'one colour for both');
    assert.ok(dancers.every(({ color }, i) => (i === 1 || i === 3 ? true : color === '')));
    await clickEmptyStage(page);
    assert.deepEqual((await selection(page)).dancers, []);
    await page.locator('#section-list button', { hasText: 'Select' }).click();
    assert.deepEqual((await selection(page)).dancers, [1, 3]);
    await page.locator('#section-list button', { hasText: 'Ungroup' }).click();
    await settle(page);
    assert.ok((await state(page)).dancers.every(({ color }) => color === ''));
    assert.equal(await page.locator('#sections').isHidden(), true);
  }));
