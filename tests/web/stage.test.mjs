// SPDX-License-Identifier: MIT
// The stage as a new user meets it: marks told apart by shape and labelled, names shown where the
// dancers are, a press near a dancer takes the dancer, selection by click, shift-click and box,
// dragged together, arranged, copied between formations; zoom and pan.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { close, dancerRgb, launch, loadExample, mouseDrag, near, openFile, pixelAt, runApp, selection, settle, shiftClick, SIX, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);
const STAGE_FILL = [0xfb, 0xfa, 0xf7];

// Records every text the stage draws (on its canvas and on the layers copied under it: the paths,
// the faint formations), with where: [{canvas, text, x, y}] since each canvas's last clear.
function recordStageTexts() {
  window.stageTexts = [];
  const prototype = CanvasRenderingContext2D.prototype;
  const { fillText, clearRect } = prototype;
  const ofStage = (context) => context.canvas.id.startsWith('stage');
  prototype.fillText = function recorded(text, x, y, ...rest) {
    if (ofStage(this)) window.stageTexts.push({ canvas: this.canvas.id, text: String(text), x, y });
    return fillText.call(this, text, x, y, ...rest);
  };
  prototype.clearRect = function cleared(...args) {
    if (ofStage(this)) window.stageTexts = window.stageTexts.filter((entry) => entry.canvas !== this.canvas.id);
    return clearRect.apply(this, args);
  };
}
const stageTexts = (page) => page.evaluate(() => window.stageTexts);

test('start, end and key formation marks differ in shape as well as fill, and carry the dancer’s initials or number', () =>
  withApp({}, async ({ page }) => {
    await page.addInitScript(recordStageTexts);
    await page.reload();
    await settle(page);
    await openFile(page, { ...SIX, dancers: [{ name: 'Ana Lopez' }, { name: 'Ben' }, {}, {}, {}, {}], formations: [{ t: 0.5, at: SIX.start.map(([x, y]) => [x, y - 120]) }] }, 'six.json');
    const piece = await state(page);
    // The same dancer in each formation, edited in turn (its marks drawn strong): the corner of a
    // mark's box lies inside a square (end) but outside a circle (start) and a triangle (key). The
    // corners looked at are away from the dancer's path (it runs up and to the right) and links:
    // c = r - 2.5 across and down (r the mark's radius, 10 to 12 px here) lies inside the square
    // (r - 1 across, its outline the last pixel) but 1.41 c from the centre, outside the circle
    // (r - 0.5 with its stroke).
    const r = await page.evaluate(async () => (await import('./stage/hit-test.js')).markRadius(window.sambaApp.view().scale));
    const corner = Math.floor(r - 2.5);
    await page.click('#go-end');
    await settle(page);
    const [ex, ey] = await toScreen(page, piece.end[0]);
    assert.deepEqual(await pixelAt(page, [ex + corner, ey + corner]), await dancerRgb(page, 0), 'the end is a filled square');
    await page.click('#go-start');
    await settle(page);
    const [sx, sy] = await toScreen(page, piece.start[0]);
    assert.deepEqual(await pixelAt(page, [sx - corner, sy + corner]), STAGE_FILL, 'the start is round');
    assert.deepEqual(await pixelAt(page, [sx, sy + 6]), [255, 255, 255], 'and hollow');
    await page.locator('.keyframe').first().click();
    await settle(page);
    const [kx, ky] = await toScreen(page, piece.formations[0].at[0]);
    assert.deepEqual(await pixelAt(page, [kx - 7, ky + 5]), await dancerRgb(page, 0), 'a key formation’s mark is filled');
    assert.deepEqual(await pixelAt(page, [kx - corner, ky - corner - 3]), STAGE_FILL, 'and pointed (a triangle)');
    // Labels: the initials of a named dancer, the number of an unnamed one, inside each of its marks.
    const texts = await stageTexts(page);
    for (const [i, label] of [[0, 'AL'], [1, 'Be'], [2, '3']]) {
      for (const place of [piece.start[i], piece.end[i], piece.formations[0].at[i]]) {
        const [x, y] = await page.evaluate((p) => {
          const box = document.getElementById('stage').getBoundingClientRect();
          const [px, py] = window.sambaApp.toScreen(p);
          return [px - box.left, py - box.top];
        }, place);
        assert.ok(texts.some((t) => t.text === label && Math.abs(t.x - x) < 1 && Math.abs(t.y - y) < 3), `${label} drawn at ${x}, ${y}`);
      }
    }
    // Names are drawn beside the marks of the formation being edited.
    const drawn = await page.evaluate(() => window.sambaApp.drawnNames());
    assert.deepEqual(drawn.map(({ text }) => text).sort(), ['Ana Lopez', 'Ben']);
  }));

test('24 dancers are drawn in 24 different colours', () =>
  withApp({}, async ({ page }) => {
    const start = Array.from({ length: 24 }, (_, i) => [60 + 140 * (i % 6), 80 + 110 * Math.floor(i / 6)]);
    await openFile(page, { start, end: start }, 'grid.json');
    await page.click('#go-end');
    await settle(page);
    const colours = [];
    for (let i = 0; i < 24; ++i) {
      const [x, y] = await toScreen(page, start[i]);
      colours.push((await pixelAt(page, [x + 7, y + 7])).join());
    }
    assert.equal(new Set(colours).size, 24, colours.join(' '));
  }));

test('names are drawn where the dancers are at the time shown, during playback too, and never over each other', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, { ...SIX, dancers: SIX.start.map((_, i) => ({ name: `Dancer number ${i + 1} with a long name to shorten` })) }, 'named.json');
    await page.locator('#time').fill('500');
    await settle(page);
    const drawn = await page.evaluate(() => window.sambaApp.drawnNames());
    assert.ok(drawn.length >= 4, `${drawn.length} names drawn`);
    for (const { dancer, text, rect } of drawn) {
      assert.ok(Array.from(text).length <= 24 && text.endsWith('…'), `"${text}" is shortened`);
      const [x, y] = await page.evaluate(([i]) => {
        const box = document.getElementById('stage').getBoundingClientRect();
        const [px, py] = window.sambaApp.toScreen(window.sambaApp.positionAt(i, 0.5));
        return [px - box.left, py - box.top];
      }, [dancer]);
      const gap = Math.max(rect.x - x, x - (rect.x + rect.width), rect.y - y, y - (rect.y + rect.height), 0);
      assert.ok(gap < 20, `the name of dancer ${dancer} is ${gap} px from where it is at t = 0.5`);
    }
    for (let a = 0; a < drawn.length; ++a)
      for (let b = a + 1; b < drawn.length; ++b) {
        const [p, q] = [drawn[a].rect, drawn[b].rect];
        assert.ok(p.x + p.width <= q.x || q.x + q.width <= p.x || p.y + p.height <= q.y || q.y + q.height <= p.y, 'names do not overlap');
      }
    // Playing: the names move with the dancers.
    await page.click('#play');
    await page.waitForFunction(() => window.sambaApp.selection().time > 0.6);
    const moving = await page.evaluate(() => window.sambaApp.drawnNames());
    assert.ok(moving.length >= 4 && moving.some((name, k) => drawn[k] && (name.rect.x !== drawn[k].rect.x || name.rect.y !== drawn[k].rect.y)));
  }));

test('a press 15 px from a dancer’s end mark, on its path, moves the dancer; it does not pin the path', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1a');
    const before = await state(page);
    const end = before.end[0];
    // The path arrives at the end from the left: 15 pixels back along it.
    const near15 = await page.evaluate(([x, y]) => {
      const toward = window.sambaApp.positionAt(0, 0.97);
      const [ex, ey] = window.sambaApp.toScreen([x, y]);
      const [tx, ty] = window.sambaApp.toScreen(toward);
      const length = Math.hypot(tx - ex, ty - ey);
      return [ex + ((tx - ex) * 15) / length, ey + ((ty - ey) * 15) / length];
    }, end);
    await page.mouse.move(...near15);
    await page.mouse.down();
    await page.mouse.move(near15[0] - 40, near15[1] + 30, { steps: 6 });
    await page.mouse.up();
    await settle(page);
    const after = await state(page);
    assert.deepEqual(after.pins, [], 'no pin');
    const unit = await page.evaluate(() => window.sambaApp.view().scale);
    assert.ok(near(after.end[0], [end[0] - 40 / unit, end[1] + 30 / unit], 1), `the end moved to ${after.end[0]}`);
  }));

test('click, shift-click and a box select dancers; dragging one of them moves them all, one undo step', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    const piece = await state(page);
    await page.mouse.click(...(await toScreen(page, piece.start[0])));
    await shiftClick(page, piece.start[5]);
    assert.deepEqual((await selection(page)).dancers, [0, 5]);
    // A box around the middle four dancers' start marks, from the empty stage.
    await mouseDrag(page, [210, 340], [590, 265]);
    assert.deepEqual((await selection(page)).dancers, [1, 2, 3, 4]);
    assert.deepEqual(await state(page), piece, 'a box moves nobody');
    await mouseDrag(page, piece.start[2], [piece.start[2][0] + 30, piece.start[2][1] + 60]);
    const moved = await state(page);
    for (let i = 0; i < 6; ++i) {
      const expected = i >= 1 && i <= 4 ? [piece.start[i][0] + 30, piece.start[i][1] + 60] : piece.start[i];
      assert.ok(near(moved.start[i], expected), `dancer ${i} at ${moved.start[i]}`);
    }
    assert.deepEqual(moved.end, piece.end);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), piece, 'one undo step');
  }));

test('arrange the selection in a line, a circle or a block, in the formation being edited', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    await page.click('#go-end');
    await page.keyboard.press('Control+a');
    await page.click('#arrange-line');
    await settle(page);
    const { end, start } = await state(page);
    assert.ok(end.every(([, y]) => close(y, end[0][1], 1e-9)), 'a line');
    const xs = end.map(([x]) => x).sort((a, b) => a - b);
    const gaps = xs.slice(1).map((x, i) => x - xs[i]);
    assert.ok(gaps.every((gap) => close(gap, gaps[0], 1e-9) && gap > 0), 'evenly spaced');
    assert.deepEqual(start, SIX.start);
    assert.match(await statusText(page), /Arranged 6 dancers in a line in the end/);
    await page.click('#arrange-block');
    await settle(page);
    const block = (await state(page)).end;
    assert.equal(new Set(block.map(([, y]) => y)).size, 2, 'a block of two rows of three');
  }));

test('Ctrl+C and Ctrl+V copy the selected dancers’ places from one formation into another', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, SIX, 'six.json');
    const piece = await state(page);
    await page.mouse.click(...(await toScreen(page, piece.start[1])));
    await shiftClick(page, piece.start[2]);
    await page.keyboard.press('Control+c');
    assert.match(await statusText(page), /Copied the places of Dancer 2 and Dancer 3 in the start/);
    await page.keyboard.press('PageDown');
    await settle(page);
    assert.equal((await selection(page)).formation, 'end');
    await page.keyboard.press('Control+v');
    await settle(page);
    const pasted = await state(page);
    assert.deepEqual(pasted.end[1], pasted.start[1]);
    assert.deepEqual(pasted.end[2], pasted.start[2]);
    assert.deepEqual(pasted.end[0], piece.end[0]);
    // Three selected for two copied: nothing is pasted, and the message says why.
    await page.keyboard.press('Control+a');
    await page.keyboard.press('Escape');
    for (const i of [3, 4, 5]) await shiftClick(page, pasted.end[i]);
    await page.keyboard.press('Control+v');
    await settle(page);
    assert.deepEqual(await state(page), pasted);
    assert.match(await statusText(page), /Nothing was pasted: 2 places were copied but 3 are selected/);
  }));

test('zoom with Ctrl+wheel about the pointer, pan with the wheel and Ctrl+arrows, fit with 0; a piece larger than the stage opens fitted', () =>
  withApp({}, async ({ page }) => {
    await openFile(page, { start: [[-400, -200], [1200, 700]], end: [[1100, -150], [-300, 650]] }, 'wide.json');
    const box = await page.locator('#stage').boundingBox();
    for (const point of [[-400, -200], [1200, 700], [1100, -150], [-300, 650]]) {
      const [x, y] = await toScreen(page, point);
      assert.ok(x > box.x && x < box.x + box.width && y > box.y && y < box.y + box.height, `${point} in view`);
    }
    const fitted = await page.evaluate(() => window.sambaApp.view());
    // Whole pixels: a mouse event's clientX and clientY are whole, whatever was asked.
    const pointer = [Math.round(box.x + box.width * 0.3), Math.round(box.y + box.height * 0.6)];
    const under = await page.evaluate(([x, y]) => {
      const { scale, offset } = window.sambaApp.view();
      const canvas = document.getElementById('stage').getBoundingClientRect();
      return [(x - canvas.left - offset[0]) / scale, (y - canvas.top - offset[1]) / scale];
    }, pointer);
    await page.mouse.move(...pointer);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -300);
    await page.keyboard.up('Control');
    await page.waitForFunction((scale) => window.sambaApp.view().scale > scale, fitted.scale);
    const zoomed = await page.evaluate(() => window.sambaApp.view());
    const [ux, uy] = await toScreen(page, under);
    assert.ok(close(ux, pointer[0], 0.5) && close(uy, pointer[1], 0.5), 'the point under the pointer stayed');
    await page.mouse.wheel(0, 120);
    await page.waitForFunction((y) => window.sambaApp.view().offset[1] !== y, zoomed.offset[1]);
    const panned = await page.evaluate(() => window.sambaApp.view());
    assert.equal(panned.scale, zoomed.scale);
    assert.ok(close(panned.offset[1], zoomed.offset[1] - 120, 1e-6), 'the wheel pans');
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+ArrowRight');
    const right = await page.evaluate(() => window.sambaApp.view());
    assert.ok(close(right.offset[0], panned.offset[0] - 40, 1e-6) && right.offset[1] === panned.offset[1], 'Ctrl+→ shows what lies to the right');
    await page.keyboard.press('0');
    assert.deepEqual(await page.evaluate(() => window.sambaApp.view()), fitted);
    await page.keyboard.press('+');
    assert.ok((await page.evaluate(() => window.sambaApp.view())).scale > fitted.scale);
    await page.click('#zoom-out');
    await page.click('#zoom-out');
    assert.ok((await page.evaluate(() => window.sambaApp.view())).scale < fitted.scale);
    await page.click('#zoom-fit');
    assert.deepEqual(await page.evaluate(() => window.sambaApp.view()), fitted);
  }));
