// SPDX-License-Identifier: MIT
// The page as a user meets it: the first view, dragging with mouse, pen and touch, playback, adding,
// deleting and linking dancers, the settings, the convergence plot, the examples, undo and redo, and
// the canvas at high pixel density and at phone width.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { animationFrames, close, dancerRgb, launch, loadExample, markPixel, mouseDrag, openAdvanced, pixelAt, result, runApp, settle, shiftClick, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());


const withApp = (options, body) => runApp(session, options, body);

test('opens on a steadied example: start, end, trajectories and links drawn', () =>
  withApp({}, async ({ page }) => {
    const choreography = await state(page);
    const computed = await result(page);
    const n = choreography.start.length;
    assert.ok(n >= 10, 'the first example is a group');
    assert.ok(choreography.links.length > 0);
    assert.equal(computed.frames.length, choreography.settings.frames + 2);
    assert.deepEqual(computed.frames[0], choreography.start);
    assert.deepEqual(computed.frames.at(-1), choreography.end);
    assert.ok(computed.passes > 1, 'SAMBA ran passes');
    // An end position is a filled square of the dancer's colour, a start position a hollow circle
    // (white inside).
    const endPixel = await markPixel(page, choreography.end[0], 'end');
    const startPixel = await markPixel(page, choreography.start[0], 'start');
    assert.notDeepEqual(endPixel, [255, 255, 255]);
    assert.deepEqual(startPixel, [255, 255, 255]);
    // The trajectory passes through its middle frame: a drawn (non-stage-coloured) pixel there.
    const middle = computed.frames[Math.floor(computed.frames.length / 2)][0];
    assert.notDeepEqual(await pixelAt(page, await toScreen(page, middle)), [251, 250, 247]);
  }));

test('dragging an end position with the mouse recomputes while dragging, and commits once', () =>
  withApp({}, async ({ page }) => {
    const before = await state(page);
    const from = before.end[3];
    const to = [from[0] - 60, from[1] + 45];
    let midDrag = null;
    await mouseDrag(page, from, to, {
      whileDragging: async () => {
        await settle(page);
        midDrag = { state: await state(page), result: await result(page) };
      },
    });
    // While the button was still down, the solver had already answered for the moved dancer.
    assert.ok(close(midDrag.state.end[3][0], to[0]) && close(midDrag.state.end[3][1], to[1]));
    assert.deepEqual(midDrag.result.frames.at(-1)[3], midDrag.state.end[3]);
    const after = await state(page);
    assert.deepEqual(after.end[3], midDrag.state.end[3]);
    assert.deepEqual(after.start, before.start);
    // One drag, one undo step.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual((await state(page)).end, before.end);
  }));

test('dragging works with a pen and with touch (pointer events)', () =>
  withApp({ contextOptions: { hasTouch: true } }, async ({ page }) => {
    const cdp = await page.context().newCDPSession(page);
    const before = await state(page);

    const [px, py] = await toScreen(page, before.start[0]);
    const penTo = [before.start[0][0] + 30, before.start[0][1] + 20];
    const [qx, qy] = await toScreen(page, penTo);
    const pen = (type, x, y, buttons) =>
      cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', buttons, clickCount: 1, pointerType: 'pen' });
    await pen('mouseMoved', px, py, 0);
    await pen('mousePressed', px, py, 1);
    for (let s = 1; s <= 5; ++s) await pen('mouseMoved', px + ((qx - px) * s) / 5, py + ((qy - py) * s) / 5, 1);
    await pen('mouseReleased', qx, qy, 0);
    await settle(page);
    const afterPen = await state(page);
    assert.ok(close(afterPen.start[0][0], penTo[0]) && close(afterPen.start[0][1], penTo[1]), `pen moved to ${afterPen.start[0]}`);

    const [tx, ty] = await toScreen(page, before.end[1]);
    const touchTo = [before.end[1][0] - 40, before.end[1][1] + 30];
    const [ux, uy] = await toScreen(page, touchTo);
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });
    await touch('touchStart', [{ x: tx, y: ty }]);
    for (let s = 1; s <= 5; ++s) await touch('touchMove', [{ x: tx + ((ux - tx) * s) / 5, y: ty + ((uy - ty) * s) / 5 }]);
    await touch('touchEnd', []);
    await settle(page);
    const afterTouch = await state(page);
    assert.ok(close(afterTouch.end[1][0], touchTo[0], 1) && close(afterTouch.end[1][1], touchTo[1], 1), `touch moved to ${afterTouch.end[1]}`);
    assert.deepEqual((await result(page)).frames.at(-1)[1], afterTouch.end[1]);
  }));

test('play, pause and scrub: the dancer is drawn at its interpolated position', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1a');
    await page.click('#play');
    await page.waitForFunction(() => Number(document.getElementById('time').value) > 100);
    await page.click('#play');
    const paused = await page.inputValue('#time');
    await animationFrames(page, 10);
    assert.equal(await page.inputValue('#time'), paused, 'pause stops time');
    assert.ok(Number(paused) > 0 && Number(paused) < 1000);

    await page.locator('#time').fill('500');
    await settle(page);
    assert.equal(await page.textContent('#time-label'), 't = 0.50');
    const where = await page.evaluate(async () => {
      const { positionAt } = await import('./stage/curves.js');
      const { frames } = window.sambaApp.result();
      const flat = frames.flat(2);
      return window.sambaApp.toScreen(positionAt(flat, 1, 0, 0.5));
    });
    const choreography = await state(page);
    const expected = choreography.start[0].map((v, k) => (v + choreography.end[0][k]) / 2);
    // One dancer moves linearly: halfway at t = 0.5.
    const halfway = await toScreen(page, expected);
    assert.ok(close(where[0], halfway[0], 0.5) && close(where[1], halfway[1], 0.5));
    // Below its label, the disc of the dancer at that time is of the dancer's colour.
    assert.deepEqual(await pixelAt(page, [where[0], where[1] + 6.5]), await dancerRgb(page, 0), 'the dancer is drawn in its colour there');
  }));

test('add a dancer by double-clicking, delete it with the Delete key and with the button', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1d');
    const [x, y] = await toScreen(page, [400, 450]);
    await page.mouse.dblclick(x, y);
    await settle(page);
    let choreography = await state(page);
    assert.equal(choreography.start.length, 4);
    assert.ok(close(choreography.start[3][0], 400) && close(choreography.start[3][1], 450));
    assert.equal(choreography.settings.motion, 'samba', 'SAM moves three dancers only: back to SAMBA');
    assert.equal((await result(page)).frames[0].length, 4);

    await page.keyboard.press('Delete');
    await settle(page);
    choreography = await state(page);
    assert.equal(choreography.start.length, 3);
    assert.match(await statusText(page), /Removed Dancer 4 from the piece/);

    const [sx, sy] = await toScreen(page, choreography.start[0]);
    await page.mouse.click(sx, sy);
    await page.click('#delete');
    await settle(page);
    choreography = await state(page);
    assert.equal(choreography.start.length, 2);
    assert.deepEqual(choreography.links, [[0, 1]], 'links of the deleted dancer are gone, the rest renumbered');
  }));

test('select two dancers with click and shift-click, then make them hold hands and let go with the button', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1a');
    const [x, y] = await toScreen(page, [400, 450]);
    await page.mouse.dblclick(x, y);
    await settle(page);
    assert.deepEqual((await state(page)).links, []);
    await page.mouse.click(...(await toScreen(page, (await state(page)).start[0])));
    await shiftClick(page, (await state(page)).start[1]);
    await settle(page);
    assert.deepEqual((await page.evaluate(() => window.sambaApp.selection())).dancers, [0, 1]);
    assert.deepEqual((await state(page)).links, [], 'shift-click selects; it links nobody');
    assert.equal(await page.textContent('#link'), 'Hold hands');
    await page.click('#link');
    await settle(page);
    assert.deepEqual((await state(page)).links, [[0, 1]]);
    assert.equal(await page.textContent('#link'), 'Let go');
    await page.click('#link');
    await settle(page);
    assert.deepEqual((await state(page)).links, []);
    assert.equal(await page.textContent('#link'), 'Hold hands');
  }));

test('settings: radius, frames, solver, spread, schedule and motion, with motions a group cannot use disabled', () =>
  withApp({}, async ({ page }) => {
    await openAdvanced(page);
    assert.equal(await page.locator('#motion option[value=spiral]').isDisabled(), true);
    assert.equal(await page.locator('#motion option[value=sam]').isDisabled(), true);
    assert.match(await page.textContent('#motion-note'), /two dancers/);
    // The spread and its schedule steer the paper's Algorithm 1 only.
    assert.equal((await state(page)).settings.solver, 'steady');
    assert.equal(await page.locator('#spread').isDisabled(), true);
    assert.equal(await page.locator('#schedule').isDisabled(), true);
    const steadyPasses = (await result(page)).passes;
    await page.selectOption('#solver', 'paper');
    await settle(page);
    assert.equal((await state(page)).settings.solver, 'paper');
    assert.equal(await page.locator('#spread').isDisabled(), false);
    assert.match(await page.textContent('#solver-note'), /paper/);
    assert.notEqual((await result(page)).passes, steadyPasses);

    await page.locator('#radius').fill('220');
    await page.locator('#frames').fill('12');
    await page.locator('#frames').dispatchEvent('change');
    await page.locator('#spread').fill('4');
    await page.locator('#spread').dispatchEvent('change');
    await page.selectOption('#schedule', 'fixed');
    await settle(page);
    const { settings } = await state(page);
    assert.deepEqual([settings.radius, settings.frames, settings.solver, settings.spread, settings.schedule], [220, 12, 'paper', 4, 'fixed']);
    assert.equal((await result(page)).frames.length, 14);

    await page.selectOption('#motion', 'linear');
    await settle(page);
    const linear = await result(page);
    assert.equal(linear.passes, 0);
    const choreography = await state(page);
    const [x0, y0] = choreography.start[0];
    const [x1, y1] = choreography.end[0];
    const [mx, my] = linear.frames[7][0];
    assert.ok(close(mx, x0 + ((x1 - x0) * 7) / 13, 1e-9) && close(my, y0 + ((y1 - y0) * 7) / 13, 1e-9), 'linear is linear');

    await loadExample(page, 'figure-2');
    assert.equal(await page.locator('#motion option[value=spiral]').isDisabled(), false);
    assert.equal(await page.locator('#motion option[value=sam]').isDisabled(), true);
    await page.selectOption('#motion', 'spiral');
    await settle(page);
    const spiral = await result(page);
    await page.selectOption('#motion', 'dynamic');
    await settle(page);
    assert.notDeepEqual((await result(page)).frames, spiral.frames, 'the motions differ');
  }));

test('the radius circle is drawn around the hovered dancer', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1a');
    const choreography = await state(page);
    const [cx, cy] = await toScreen(page, choreography.end[0]);
    const ringPixels = () =>
      page.evaluate(([x, y, radiusStage]) => {
        const canvas = document.getElementById('stage');
        const box = canvas.getBoundingClientRect();
        const ratio = canvas.width / box.width;
        const [sx] = window.sambaApp.toScreen([0, 0]);
        const [sx1] = window.sambaApp.toScreen([1, 0]);
        const radius = radiusStage * (sx1 - sx);
        const g = canvas.getContext('2d');
        let drawn = 0;
        for (let a = 0; a < 360; a += 3) {
          const px = (x - box.left + radius * Math.cos((a * Math.PI) / 180)) * ratio;
          const py = (y - box.top + radius * Math.sin((a * Math.PI) / 180)) * ratio;
          const d = g.getImageData(Math.round(px) - 1, Math.round(py) - 1, 3, 3).data;
          for (let k = 0; k < d.length; k += 4) if (d[k + 3] > 0 && !(d[k] > 240 && d[k + 1] > 240 && d[k + 2] > 235)) { drawn++; break; }
        }
        return drawn;
      }, [cx, cy, choreography.settings.radius]);
    const without = await ringPixels();
    await page.mouse.move(cx, cy);
    await settle(page);
    const withHover = await ringPixels();
    assert.ok(withHover > without + 40, `ring samples drawn: ${without} before hovering, ${withHover} after`);
  }));

test('the convergence plot shows the error per pass, the passes and the time', () =>
  withApp({}, async ({ page }) => {
    await openAdvanced(page);
    const computed = await result(page);
    assert.ok(computed.history.length === computed.passes && computed.passes > 1);
    const stats = await page.textContent('#stats');
    // "on 2 threads" where the passes were shared (threads.test.mjs).
    assert.match(stats, new RegExp(`^${computed.passes} passes · error [0-9.e+-]+ · [0-9.]+ ms( on \\d threads)?$`));
    const inked = await page.evaluate(() => {
      const canvas = document.getElementById('convergence');
      const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let red = 0;
      for (let k = 0; k < data.length; k += 4) if (data[k] > 180 && data[k + 1] < 120 && data[k + 3] > 0) red++;
      return red;
    });
    assert.ok(inked > 50, 'the error curve is drawn');
  }));

test('every example loads and is computed', () =>
  withApp({}, async ({ page }) => {
    const ids = await page.locator('#example option').evaluateAll((options) => options.map((option) => option.value));
    for (const id of ['figure-1a', 'figure-1b', 'figure-1c', 'figure-1d', 'figure-2', 'figure-3', 'figure-4', 'figure-7', 'line-to-circle', 'line-circle-v'])
      assert.ok(ids.includes(id), `example ${id}`);
    for (const id of ids) {
      await loadExample(page, id);
      const choreography = await state(page);
      const computed = await result(page);
      // The solver adds a frame at the time of a key formation between evenly spaced frames, and
      // then gives every frame's time.
      assert.equal(computed.frames.length, computed.times?.length ?? choreography.settings.frames + 2, id);
      assert.equal(computed.frames[0].length, choreography.start.length, id);
      assert.ok(computed.frames.flat(2).every(Number.isFinite), id);
      assert.doesNotMatch(await page.locator('#status').getAttribute('class') ?? '', /problem/, id);
    }
    await loadExample(page, 'figure-3');
    const stays = await state(page);
    assert.deepEqual(stays.start[0], stays.end[0], 'figure 3: one dancer stays in place');
  }));

test('undo and redo with Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and the buttons', () =>
  withApp({}, async ({ page }) => {
    await openAdvanced(page);
    const original = await state(page);
    await page.locator('#frames').fill('10');
    await page.locator('#frames').dispatchEvent('change');
    await page.locator('#frames').blur();
    await settle(page);
    const edited = await state(page);
    assert.equal(edited.settings.frames, 10);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), original);
    await page.keyboard.press('Control+Shift+z');
    await settle(page);
    assert.deepEqual(await state(page), edited);
    await page.click('#undo');
    await settle(page);
    assert.deepEqual(await state(page), original);
    await page.keyboard.press('Control+y');
    await settle(page);
    assert.deepEqual(await state(page), edited);
    assert.equal((await result(page)).frames.length, 12);
  }));

test('the canvas is sharp at devicePixelRatio 2 and fills the window', () =>
  withApp({ contextOptions: { deviceScaleFactor: 2 } }, async ({ page }) => {
    const size = await page.evaluate(() => {
      const canvas = document.getElementById('stage');
      const box = canvas.getBoundingClientRect();
      return { width: canvas.width, height: canvas.height, cssWidth: box.width, cssHeight: box.height, window: [innerWidth, innerHeight] };
    });
    assert.equal(size.width, Math.round(size.cssWidth * 2));
    assert.equal(size.height, Math.round(size.cssHeight * 2));
    assert.ok(size.cssWidth > size.window[0] * 0.6 && size.cssHeight > size.window[1] * 0.75);
  }));

test('works at phone width (390 px, touch)', () =>
  withApp({ contextOptions: { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true, deviceScaleFactor: 3 } }, async ({ page }) => {
    const layout = await page.evaluate(() => {
      const box = document.getElementById('stage').getBoundingClientRect();
      return { scrollWidth: document.documentElement.scrollWidth, width: box.width, height: box.height };
    });
    assert.ok(layout.scrollWidth <= 390, `no sideways scrolling (${layout.scrollWidth})`);
    assert.ok(layout.width >= 370 && layout.height >= 250);
    const before = await state(page);
    const [x, y] = await toScreen(page, before.end[0]);
    const [u, v] = await toScreen(page, [before.end[0][0] - 50, before.end[0][1] + 50]);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
    for (let s = 1; s <= 4; ++s) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + ((u - x) * s) / 4, y: y + ((v - y) * s) / 4 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await settle(page);
    const after = await state(page);
    assert.ok(close(after.end[0][0], before.end[0][0] - 50, 1.5) && close(after.end[0][1], before.end[0][1] + 50, 1.5));
  }));
