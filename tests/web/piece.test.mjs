// SPDX-License-Identifier: MIT
// What is open and what it is called: the examples menu names no example once something else is
// open, Save names the file after the piece and says so, a file keeps the sections it was written
// with, messages go once they stop being true, the main screen speaks a choreographer's words, and
// the page on a phone.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { launch, loadExample, nameField, openFile, runApp, selection, settle, SIX, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

async function save(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
  return { name: download.suggestedFilename(), text: await readFile(await download.path(), 'utf8') };
}

test('the examples menu names no example once a file or a link is open; the piece’s title says what is open, and Save uses it', async () => {
  await withApp({}, async ({ page }) => {
    assert.equal(await page.inputValue('#title'), 'Figure 4: a group');
    await loadExample(page, 'figure-7');
    assert.equal(await page.inputValue('#example'), '', 'the menu is a menu: it shows “Examples…” again');
    assert.equal(await page.inputValue('#title'), 'Figure 7: two clusters');
    let saved = await save(page);
    assert.equal(saved.name, 'figure-7-two-clusters.samba.json');
    assert.equal(await statusText(page), 'Saved the piece as “figure-7-two-clusters.samba.json” (in your downloads).');
    // A file without a title takes its name's.
    await openFile(page, SIX, 'rehearsal 3.json');
    assert.equal(await page.inputValue('#title'), 'rehearsal 3');
    assert.equal(await page.locator('#example option:checked').textContent(), 'Examples…');
    saved = await save(page);
    assert.equal(saved.name, 'rehearsal-3.samba.json', 'saved under its title');
    assert.deepEqual(JSON.parse(saved.text), await state(page));
    assert.equal(JSON.parse(saved.text).title, 'rehearsal 3');
  });
  // A link of a piece without a title: untitled, saved as "piece".
  await withApp({ fragment: fragmentOf(JSON.stringify(SIX)) }, async ({ page }) => {
    assert.equal(await page.inputValue('#title'), '');
    assert.equal(await page.getAttribute('#title', 'placeholder'), 'Untitled piece');
    assert.equal((await save(page)).name, 'piece.samba.json');
  });
});

test('a file opens and saves with the sections it was written with: none that it left out is added', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, { ...SIX, limits: { spacing: 1 } }, 'limits only.json');
    const saved = JSON.parse((await save(page)).text);
    assert.equal(saved.limits.spacing, 1);
    assert.ok(!('stage' in saved) && !('timing' in saved), `saved with ${Object.keys(saved).join(', ')}`);
    await openFile(page, { ...SIX, timing: { tempo: 96 }, stage: { width: 20, depth: 10 } }, 'stage and timing.json');
    const again = JSON.parse((await save(page)).text);
    assert.deepEqual([again.stage.width, again.timing.tempo, 'limits' in again], [20, 96, false]);
  }));

test('messages go once they stop being true', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.locator('#roster-list .remove').nth(2).click();
    await settle(page);
    assert.match(await statusText(page), /Removed Dancer 3 from the piece/);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.equal(await statusText(page), 'Undid: Removed Dancer 3 from the piece. Redo (Ctrl+Shift+Z) does it again.', 'the dancer is back: the message says so');
    // A problem goes once something else is done.
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+v');
    assert.match(await statusText(page), /Nothing was pasted/);
    await page.mouse.click(...(await toScreen(page, SIX.start[0])));
    assert.equal(await statusText(page), '');
    assert.equal(await page.locator('#status.problem').count(), 0);
  }));

test('the main screen speaks a choreographer’s words; the solver’s terms are in the Advanced panel', () =>
  withApp({}, async ({ page }) => {
    // What the page shows (a closed panel shows only its summary).
    const visible = await page.evaluate(() => document.body.innerText);
    assert.doesNotMatch(visible, /LISAMA|radius|spread|passes|steadiness|convergence/i);
    assert.match(visible, /Dancers \(20\)/);
    assert.match(visible, /Add dancer/);
    assert.equal(await page.locator('#advanced').evaluate((details) => details.open), false, 'Advanced starts closed');
    await page.click('#advanced summary');
    assert.match(await page.locator('#advanced').innerText(), /Neighbourhood radius r[\s\S]*Starting spread[\s\S]*Convergence/);
  }));

const phone = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 3 };

test('on a phone: every toolbar button and the title in view, the stage as wide as the phone, the roster right under the timeline, names apart', () =>
  withApp({ contextOptions: phone }, async ({ page }) => {
    await openFile(page, { ...SIX, dancers: SIX.start.map((_, i) => ({ name: ['Ana', 'Ben', 'Cleo', 'Dee', 'Eli', 'Fay'][i] })) }, 'six.json');
    const layout = await page.evaluate(() => {
      const box = (id) => document.getElementById(id).getBoundingClientRect();
      return {
        scrollWidth: document.documentElement.scrollWidth,
        tools: [...document.querySelectorAll('.toolbar button, .toolbar select, .toolbar input:not([hidden])')].map((element) => ({ id: element.id, ...element.getBoundingClientRect().toJSON() })),
        stage: box('stage'),
        timelineBottom: box('timeline').bottom,
        rosterTop: box('roster').top,
        selectionTop: box('selection').top,
        advancedTop: box('advanced').top,
      };
    });
    assert.ok(layout.scrollWidth <= 390, `no sideways scrolling (${layout.scrollWidth})`);
    for (const tool of layout.tools) assert.ok(tool.left >= 0 && tool.right <= 390 && tool.width > 0, `${tool.id} in view (${tool.left} to ${tool.right})`);
    assert.ok(layout.tools.find(({ id }) => id === 'title').width >= 300, 'the title across the phone');
    assert.ok(layout.stage.width >= 388 && layout.stage.height >= 260, `stage ${layout.stage.width} x ${layout.stage.height}`);
    // The stage (800 x 500 units) drawn across the phone's width.
    const [left] = await toScreen(page, [0, 0]);
    const [right] = await toScreen(page, [800, 500]);
    assert.ok(right - left >= 350, `the stage is drawn ${right - left} px wide`);
    assert.ok(layout.selectionTop >= layout.timelineBottom && layout.rosterTop < layout.advancedTop, 'selection and roster come before the solver’s settings');
    const drawn = await page.evaluate(() => window.sambaApp.drawnNames());
    assert.equal(drawn.length, 6);
    for (let a = 0; a < drawn.length; ++a)
      for (let b = a + 1; b < drawn.length; ++b) {
        const [p, q] = [drawn[a].rect, drawn[b].rect];
        assert.ok(p.x + p.width <= q.x || q.x + q.width <= p.x || p.y + p.height <= q.y || q.y + q.height <= p.y, `${drawn[a].text} and ${drawn[b].text} apart`);
      }
    // A name can be typed at once: the first field is within one screen's scroll.
    await nameField(page, 0).tap();
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Name of dancer 1');
  }));

test('on a phone, two fingers pinch to zoom about their middle and a finger drags a dancer', () =>
  withApp({ contextOptions: phone }, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    const cdp = await page.context().newCDPSession(page);
    const before = await page.evaluate(() => window.sambaApp.view());
    const [cx, cy] = await toScreen(page, [400, 250]);
    const touch = (type, touchPoints) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints });
    await touch('touchStart', [{ x: cx - 30, y: cy, id: 1 }, { x: cx + 30, y: cy, id: 2 }]);
    for (let s = 1; s <= 6; ++s) await touch('touchMove', [{ x: cx - 30 - 10 * s, y: cy, id: 1 }, { x: cx + 30 + 10 * s, y: cy, id: 2 }]);
    await touch('touchEnd', []);
    await settle(page);
    const after = await page.evaluate(() => window.sambaApp.view());
    assert.ok(Math.abs(after.scale / before.scale - 3) < 1e-6, `zoomed ${after.scale / before.scale} times (fingers 60 then 180 px apart)`);
    const [mx, my] = await toScreen(page, [400, 250]);
    assert.ok(Math.abs(mx - cx) < 1.5 && Math.abs(my - cy) < 1.5, 'about the fingers’ middle');
    assert.deepEqual((await state(page)).start, SIX.start, 'a pinch moves nobody');
    assert.deepEqual((await selection(page)).dancers, []);
    // Zoomed in, a finger drags a dancer's start place.
    const from = await toScreen(page, SIX.start[3]);
    await touch('touchStart', [{ x: from[0], y: from[1], id: 3 }]);
    for (let s = 1; s <= 4; ++s) await touch('touchMove', [{ x: from[0] + 10 * s, y: from[1] + 8 * s, id: 3 }]);
    await touch('touchEnd', []);
    await settle(page);
    const moved = (await state(page)).start[3];
    assert.ok(Math.abs(moved[0] - (SIX.start[3][0] + 40 / after.scale)) < 1 && Math.abs(moved[1] - (SIX.start[3][1] + 32 / after.scale)) < 1, `moved to ${moved}`);
  }));
