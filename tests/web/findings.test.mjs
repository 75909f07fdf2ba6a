// SPDX-License-Identifier: MIT
// findings.test.mjs: what a new user ran into, each as that user meets it: a section's colour
// already in use, names over other dancers' marks, the page at phone width, messages in the
// file's words, the focus of the roster and of the page's first Tabs, the smaller ones (the count
// box's range, Undo's words), and the formation tools they looked for: Mirror, Straight path and
// the whole piece in straight lines, and Keep apart.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { SIX, dancerRgb, launch, markPixel, nameField, openFile, runApp, selection, settle, shiftClick, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

const EIGHT = {
  start: Array.from({ length: 8 }, (_, i) => [150 + 70 * i, 300]),
  end: Array.from({ length: 8 }, (_, i) => [150 + 70 * i, 150]),
};

// Finding 6: dancers 5 to 8 made a section turned the blue of dancer 1.
test('Make a section gives a colour no other dancer shows', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, EIGHT, 'eight.json');
    for (let i = 4; i < 8; ++i) await shiftClick(page, EIGHT.start[i]);
    await page.click('#make-section');
    await settle(page);
    const colours = await Promise.all(Array.from({ length: 8 }, (_, i) => dancerRgb(page, i)));
    const section = colours[4];
    colours.slice(5).forEach((rgb) => assert.deepEqual(rgb, section, 'one colour for the section'));
    colours.slice(0, 4).forEach((rgb, i) => assert.notDeepEqual(rgb, section, `dancer ${i + 1} shows another colour`));
    // Drawn so on the stage: the section's end squares in its colour, dancer 1's in another.
    await page.click('#go-end');
    await settle(page);
    assert.deepEqual(await markPixel(page, EIGHT.end[6], 'end'), section);
    assert.notDeepEqual(await markPixel(page, EIGHT.end[0], 'end'), section);
  }));

// Finding 7: "Carlos" was drawn over Dana's mark.
test('names are placed clear of every mark and of each other', () =>
  withApp({}, async ({ page }) => {
    // Dancers 30 units apart in a row and a tight cluster: a name right of its mark would cover the next mark.
    const names = ['Ana', 'Ben', 'Carlos', 'Dana', 'Eve', 'Federico', 'Gus', 'Hana'];
    const start = [[200, 250], [230, 250], [260, 250], [290, 250], [500, 240], [520, 255], [505, 270], [490, 255]];
    await openFile(page, { start, end: start.map(([x, y]) => [x, y + 150]), dancers: names.map((name) => ({ name })) }, 'close.json');
    const drawn = await page.evaluate(() => window.sambaApp.drawnNames());
    const r = await page.evaluate(async () => (await import('./stage/hit-test.js')).markRadius(window.sambaApp.view().scale));
    const marks = await Promise.all(start.map(async (point) => {
      const canvas = await page.evaluate((p) => {
        const box = document.getElementById('stage').getBoundingClientRect();
        const [x, y] = window.sambaApp.toScreen(p);
        return [x - box.left, y - box.top];
      }, point);
      return { x: canvas[0] - r, y: canvas[1] - r, width: 2 * r, height: 2 * r };
    }));
    const apart = (p, q) => p.x + p.width <= q.x || q.x + q.width <= p.x || p.y + p.height <= q.y || q.y + q.height <= p.y;
    assert.ok(drawn.length >= 6, `${drawn.length} names drawn`);
    for (const name of drawn) {
      marks.forEach((mark, i) => assert.ok(apart(name.rect, mark), `${name.text} covers the mark of ${names[i]}`));
      for (const other of drawn) if (other !== name) assert.ok(apart(name.rect, other.rect), `${name.text} and ${other.text} overlap`);
    }
  }));

const phone = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 };

// Finding 8: at 390 px Copy link, Undo, Redo and Keys were off the right edge, the title hidden,
// and a desktop window made narrow cut the view off.
test('at phone width every toolbar button and the title are in view, and a window made narrow fits the piece again', async () => {
  await withApp({ contextOptions: phone }, async ({ page }) => {
    for (const id of ['title', 'new', 'library', 'example', 'open', 'save', 'share', 'undo', 'redo', 'keys']) {
      const box = await page.locator(`#${id}`).boundingBox();
      assert.ok(box && box.x >= 0 && box.x + box.width <= 390 && box.y >= 0, `#${id} at ${JSON.stringify(box)}`);
    }
    await page.click('#keys');
    assert.equal(await page.isVisible('#keys-dialog'), true, 'Keys can be pressed');
  });
  await withApp({}, async ({ page }) => {
    await page.setViewportSize({ width: 390, height: 844 });
    await page.waitForFunction(() => document.getElementById('stage').getBoundingClientRect().width < 400);
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    const piece = await state(page);
    const canvas = await page.locator('#stage').boundingBox();
    for (const point of [...piece.start, ...piece.end]) {
      const [x, y] = await toScreen(page, point);
      assert.ok(x >= canvas.x && x <= canvas.x + canvas.width && y >= canvas.y && y <= canvas.y + canvas.height, `${point} in view at ${x}, ${y}`);
    }
  });
});

// Finding 9: messages spoke the file's words, and random bytes were refused as too large.
test('messages name the control and say what is wrong in words', () =>
  withApp({}, async ({ page }) => {
    await page.fill('#tempo', '500');
    await page.press('#tempo', 'Enter');
    assert.equal(await statusText(page), 'Tempo must be 20 to 400 bpm: it stays at 120.');
    await page.fill('#spacing-limit', '0');
    await page.press('#spacing-limit', 'Enter');
    assert.equal(await statusText(page), 'The spacing limit (closer than) must be more than 0 and at most 1,000 m: it stays at 0.75.');
    await page.fill('#counts', '0');
    await page.press('#counts', 'Enter');
    assert.equal(await statusText(page), 'Length must be 1 to 100,000 counts: it stays at 8.');
    const open = async (name, buffer) => {
      const before = await statusText(page);
      await page.setInputFiles('#open-file', { name, mimeType: 'application/json', buffer });
      await page.waitForFunction((previous) => {
        const text = document.getElementById('status').textContent;
        return text !== previous && text.startsWith('This file cannot be opened');
      }, before);
      return statusText(page);
    };
    assert.equal(await open('notes.json', Buffer.from('hello')), 'This file cannot be opened: it is not a SAMBA piece: its text is not JSON (the first mistake is at byte 1). Your piece is unchanged.');
    assert.equal(await open('slow.json', Buffer.from(JSON.stringify({ ...SIX, timing: { tempo: 500 } }))), 'This file cannot be opened: its tempo must be 20 to 400 bpm (timing.tempo). Your piece is unchanged.');
    // Five megabytes of random bytes: not text, not "too large".
    const random = Buffer.alloc(5 * 1024 * 1024);
    for (let k = 0; k < random.length; ++k) random[k] = (k * 2654435761) >>> 24;
    assert.equal(await open('random.json', random), 'This file cannot be opened: the file is not text, so it is not a SAMBA piece (a piece is a .samba.json file). Your piece is unchanged.');
  }));

// Finding 10: Enter in a name went to the next and selected that dancer, silently; Escape stayed
// in the field; the stage was 12 Tabs away.
test('naming keeps the selection, Escape goes back to the stage, the first Tab leads to the stage', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.mouse.click(...(await toScreen(page, SIX.start[4])));
    await nameField(page, 0).click();
    await page.keyboard.type('Ana');
    await page.keyboard.press('Enter');
    await settle(page);
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Name of dancer 2', 'Enter goes on to the next name');
    assert.deepEqual((await selection(page)).dancers, [4], 'the selection is what was clicked');
    // A shift-click now adds to that selection.
    await shiftClick(page, SIX.start[1]);
    assert.deepEqual((await selection(page)).dancers, [1, 4]);
    await nameField(page, 2).click();
    await page.keyboard.type('Cle');
    await page.keyboard.press('Escape');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'stage', 'Escape returns to the stage');
    assert.equal(await nameField(page, 2).inputValue(), '');
    // From the top of the page: Tab, Enter, and the stage has the focus.
    await page.reload();
    await settle(page);
    await page.keyboard.press('Tab');
    assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Skip to the stage');
    assert.equal(await page.locator('#skip-to-stage').isVisible(), true, 'shown once it has the focus');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => document.activeElement.id), 'stage');
  }));

// Finding 12, the smaller ones.
test('Go to count speaks of the piece’s counts; Undo and Redo say what they undid and redid; the speed limit is read with its name', () =>
  withApp({}, async ({ page }) => {
    await page.fill('#go-count', '12');
    await page.press('#go-count', 'Enter');
    assert.equal(await statusText(page), '“12” is not a count of this piece: its 8 counts are 1 to 8 (1-1 to 1-8) and it ends on count 9 (2-1).');
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+a');
    await page.click('#arrange-circle');
    await settle(page);
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.match(await statusText(page), /^Undid: Arranged 20 dancers in a circle in the start, [\d.]+ m apart\. Redo \(Ctrl\+Shift\+Z\) does it again\.$/);
    await page.click('#redo');
    await settle(page);
    assert.match(await statusText(page), /^Redid: Arranged 20 dancers in a circle/);
    assert.equal(await page.getByRole('spinbutton', { name: 'Speed limit: warn of dancers faster than this, in metres per second' }).inputValue(), '3');
    assert.equal(await page.getByRole('spinbutton', { name: 'Spacing limit: warn of dancers closer than this, in metres' }).inputValue(), '0.75');
    // On the field, the speed limit is also given in steps.
    await page.selectOption('#stage-preset', 'field');
    await settle(page);
    // 3 m/s at 120 bpm is 1.5 m a count: 4.572 m (5 yards) in 3 counts.
    assert.equal(await page.textContent('#speed-steps'), '(3 m/s is 3 to 5 at this tempo)');
  }));

test('Mirror flips the selection, or the whole formation, across the centre line', () =>
  withApp({}, async ({ page }) => {
    const piece = { ...SIX, stage: { width: 16, depth: 10, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] } };
    await openFile(page, piece, 'six.json');
    await page.mouse.click(...(await toScreen(page, SIX.start[0])));
    await page.click('#mirror');
    await settle(page);
    assert.deepEqual((await state(page)).start[0], [800 - SIX.start[0][0], SIX.start[0][1]]);
    assert.match(await statusText(page), /^Mirrored Dancer 1 across the centre line in the start\./);
    await page.keyboard.press('Escape');
    await page.locator('#stage').focus();
    await page.keyboard.press('Escape');
    await page.click('#go-end');
    await page.click('#mirror');
    await settle(page);
    assert.deepEqual((await state(page)).end, SIX.end.map(([x, y]) => [800 - x, y]));
  }));

// The closest approach of dancers a and b moving straight between frames.
function closestApproach(frames, a, b) {
  let closest = Infinity;
  for (let k = 0; k + 1 < frames.length; ++k) {
    const from = [frames[k][b][0] - frames[k][a][0], frames[k][b][1] - frames[k][a][1]];
    const to = [frames[k + 1][b][0] - frames[k + 1][a][0], frames[k + 1][b][1] - frames[k + 1][a][1]];
    const step = [to[0] - from[0], to[1] - from[1]];
    const length = step[0] * step[0] + step[1] * step[1];
    const s = length > 0 ? Math.min(1, Math.max(0, -(from[0] * step[0] + from[1] * step[1]) / length)) : 0;
    closest = Math.min(closest, Math.hypot(from[0] + s * step[0], from[1] + s * step[1]));
  }
  return closest;
}

test('Keep apart keeps every pair as far apart as straight lines would, up to the spacing limit', () =>
  withApp({}, async ({ page }) => {
    // A line of 12 through the middle of the circle they end on: the steadied paths bring pairs
    // together where straight lines keep them apart.
    const piece = {
      start: Array.from({ length: 12 }, (_, i) => [50 + 300 * i / 11, 200]),
      end: Array.from({ length: 12 }, (_, i) => [200 + 150 * Math.cos(2 * Math.PI * i / 12), 200 + 150 * Math.sin(2 * Math.PI * i / 12)]),
      stage: { width: 16, depth: 10, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
      limits: { spacing: 0.75, speed: 3 },
    };
    await openFile(page, piece, 'through.json');
    const limit = 0.75 * 50;
    const straight = [piece.start, piece.end];
    const worstKept = (frames) => {
      let worst = Infinity;
      for (let a = 0; a < 12; ++a)
        for (let b = a + 1; b < 12; ++b) {
          const target = Math.min(limit, closestApproach(straight, a, b));
          if (target > 0) worst = Math.min(worst, closestApproach(frames, a, b) / target);
        }
      return worst;
    };
    assert.ok(worstKept((await page.evaluate(() => window.sambaApp.result())).frames) < 0.5, 'steadied, some pair comes close');
    await page.getByLabel('Keep apart').check();
    await settle(page);
    assert.equal((await state(page)).settings.apart, true);
    assert.match(await statusText(page), /^Every pair kept at least as far apart/);
    assert.ok(worstKept((await page.evaluate(() => window.sambaApp.result())).frames) >= 0.9, 'kept apart');
    // Straight lines have nothing to keep apart; Undo takes Keep apart back.
    await page.check('#paths-straight');
    await settle(page);
    assert.equal(await page.isDisabled('#keep-apart'), true);
    await page.click('#undo');
    await page.click('#undo');
    await settle(page);
    assert.equal((await state(page)).settings.apart, false);
    assert.equal(await page.isChecked('#keep-apart'), false);
  }));

test('Straight path keeps a dancer on straight lines while the others are steadied; Straight lines does it for everyone, to compare', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.mouse.click(...(await toScreen(page, SIX.start[2])));
    await page.click('#straight-path');
    await settle(page);
    assert.equal(await page.getAttribute('#straight-path', 'aria-pressed'), 'true');
    assert.deepEqual((await state(page)).dancers[2], { name: '', color: '', straight: true });
    const straightAt = (i, t) => [SIX.start[i][0] + (SIX.end[i][0] - SIX.start[i][0]) * t, SIX.start[i][1] + (SIX.end[i][1] - SIX.start[i][1]) * t];
    const { frames, times } = await page.evaluate(() => window.sambaApp.result());
    frames.forEach((frame, k) => {
      const t = times ? times[k] : k / (frames.length - 1);
      assert.ok(Math.hypot(frame[2][0] - straightAt(2, t)[0], frame[2][1] - straightAt(2, t)[1]) < 1e-9, `dancer 3 on its line at frame ${k}`);
    });
    const off = frames.some((frame, k) => Math.hypot(frame[0][0] - straightAt(0, k / (frames.length - 1))[0], frame[0][1] - straightAt(0, k / (frames.length - 1))[1]) > 1);
    assert.ok(off, 'dancer 1 is steadied, off its straight line');
    // The whole piece in straight lines, and back.
    await page.check('#paths-straight');
    await settle(page);
    assert.equal((await state(page)).settings.motion, 'linear');
    await page.check('#paths-steadied');
    await settle(page);
    assert.equal((await state(page)).settings.motion, 'samba');
  }));
