// SPDX-License-Identifier: MIT
// Pins (the paper's semi-automatic option, section 6.1): dragging a point of a trajectory pins that
// dancer at that time to the place it is dragged to; a pin is a diamond that can be dragged again,
// selected and deleted, undone and redone, and it travels in the share link and the file. The
// solver meets a pin at its own time, between frames too.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { clickEmptyStage, close, dancerRgb, launch, loadExample, mouseDrag, near, pixelAt, placeAt, result, runApp, settle, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

const selection = (page) => page.evaluate(() => window.sambaApp.selection());

// Drags the point of dancer i's trajectory at time t by `offset` (stage units); returns where it
// was grabbed and where it was dropped.
async function dragTrajectory(page, i, t, offset, options) {
  const from = await placeAt(page, i, t);
  const to = [from[0] + offset[0], from[1] + offset[1]];
  await mouseDrag(page, from, to, options);
  return { from, to };
}

test('dragging a trajectory point pins that dancer at that time, recomputing while dragging', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1c');
    const before = await state(page);
    assert.deepEqual(before.pins, []);
    let midDrag = null;
    const { to } = await dragTrajectory(page, 1, 0.37, [25, 60], {
      whileDragging: async () => {
        await settle(page);
        midDrag = { state: await state(page), result: await result(page) };
      },
    });
    // While the button was still down the pin existed and the solver had answered for it.
    assert.equal(midDrag.state.pins.length, 1);
    assert.ok(near(midDrag.state.pins[0].at, to), `mid-drag pin at ${midDrag.state.pins[0].at}`);
    assert.equal(midDrag.result.frames[0].length, 2);

    const { pins, start, end } = await state(page);
    assert.equal(pins.length, 1);
    const [pin] = pins;
    assert.equal(pin.dancer, 1, 'the pressed trajectory is dancer 1');
    assert.ok(pin.t > 0 && pin.t < 1 && close(pin.t, 0.37, 0.01), `pinned at t = ${pin.t}`);
    assert.ok(near(pin.at, to), `pinned at ${pin.at}, dropped at ${to}`);
    assert.deepEqual([start, end], [before.start, before.end], 'a pin moves no start or end');
    assert.deepEqual((await selection(page)).pin, 0, 'the new pin is selected');
    assert.equal(await page.textContent('#delete'), 'Delete pin');
    assert.match(await statusText(page), /Pinned/);
    // A diamond in the dancer's colour at the pinned place.
    assert.deepEqual(await pixelAt(page, await toScreen(page, pin.at)), await dancerRgb(page, 1));
    // One drag, one undo step.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), before);
  }));

test('a pin between two frames is met at its own time, to 1e-9 (the solver honours pins)', () =>
  withApp({}, async ({ page }) => {
    for (const id of ['figure-1a', 'figure-4']) {
      await loadExample(page, id);
      const dancer = id === 'figure-1a' ? 0 : 7;
      await dragTrajectory(page, dancer, 0.4183, [20, -35]);
      const [pin] = (await state(page)).pins;
      const frames = (await state(page)).settings.frames + 1;
      assert.ok(!Number.isInteger(pin.t * frames), `t = ${pin.t} falls between evenly spaced frames`);
      const computed = await result(page);
      const there = await placeAt(page, pin.dancer, pin.t);
      assert.ok(near(there, pin.at, 1e-9), `${id}: at t = ${pin.t} the dancer is at ${there}, pinned at ${pin.at}`);
      if (computed.times) {
        assert.equal(computed.times.length, computed.frames.length);
        assert.equal(computed.times[0], 0);
        assert.equal(computed.times.at(-1), 1);
        assert.ok(computed.times.every((t, k) => k === 0 || t > computed.times[k - 1]), 'frame times increase');
      }
    }
  }));

test('a pin is dragged again, selected by a click and deleted with the Delete key; undo and redo', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1a');
    const original = await state(page);
    const { to: first } = await dragTrajectory(page, 0, 0.6, [0, 70]);
    const created = await state(page);
    const [pin] = created.pins;

    // Dragging the diamond moves the pin: same dancer, same time, new place, still one pin.
    const second = [first[0] - 40, first[1] + 20];
    await mouseDrag(page, pin.at, second);
    const moved = await state(page);
    assert.equal(moved.pins.length, 1);
    assert.equal(moved.pins[0].dancer, pin.dancer);
    assert.equal(moved.pins[0].t, pin.t);
    assert.ok(near(moved.pins[0].at, second), `moved to ${moved.pins[0].at}`);

    // Click elsewhere, then on the diamond: it is selected; Delete removes it.
    await clickEmptyStage(page);
    assert.equal((await selection(page)).pin, null);
    const [px, py] = await toScreen(page, moved.pins[0].at);
    await page.mouse.click(px, py);
    assert.equal((await selection(page)).pin, 0);
    assert.deepEqual((await state(page)).pins, moved.pins, 'a click moves nothing');
    await page.keyboard.press('Delete');
    await settle(page);
    const removed = await state(page);
    assert.deepEqual(removed.pins, []);
    assert.equal(removed.start.length, 1, 'Delete removed the pin, not the dancer');
    assert.match(await statusText(page), /Removed the pin/);

    for (const expected of [moved, created, original]) {
      await page.keyboard.press('Control+z');
      await settle(page);
      assert.deepEqual(await state(page), expected);
    }
    for (const expected of [created, moved, removed]) {
      await page.keyboard.press('Control+Shift+z');
      await settle(page);
      assert.deepEqual(await state(page), expected);
    }
  }));

test('the Delete button removes the selected pin', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1b');
    await dragTrajectory(page, 0, 0.5, [-30, 30]);
    await page.click('#delete');
    await settle(page);
    const { pins, start } = await state(page);
    assert.deepEqual(pins, []);
    assert.equal(start.length, 2);
  }));

test('pins travel in the share link and in the saved file', async () => {
  let saved;
  let fragment;
  let text;
  await withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-4');
    await dragTrajectory(page, 2, 0.3, [15, -25]);
    await dragTrajectory(page, 12, 0.71, [-20, 10]);
    saved = await state(page);
    assert.equal(saved.pins.length, 2);
    fragment = await page.evaluate(() => location.hash);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
    text = await readFile(await download.path(), 'utf8');
    assert.deepEqual(JSON.parse(text).pins, saved.pins);
  });
  await withApp({ fragment }, async ({ page }) => {
    assert.equal(JSON.stringify(await state(page)), JSON.stringify(saved), 'the link carries the pins bit for bit');
  });
  await withApp({}, async ({ page }) => {
    await page.setInputFiles('#open-file', { name: 'pinned.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => /Opened pinned\.json/.test(document.getElementById('status').textContent));
    await settle(page);
    assert.equal(JSON.stringify(await state(page)), JSON.stringify(saved), 'the file carries the pins bit for bit');
  });
});

test('deleting a dancer deletes its pins and renumbers the others', () => {
  const file = {
    start: [[150, 150], [150, 250], [150, 350]],
    end: [[650, 150], [650, 250], [650, 350]],
    pins: [
      { dancer: 0, t: 0.5, at: [400, 100] },
      { dancer: 1, t: 0.25, at: [260, 280] },
      { dancer: 2, t: 0.75, at: [520, 380] },
    ],
  };
  return withApp({ fragment: fragmentOf(JSON.stringify(file)) }, async ({ page }) => {
    const [x, y] = await toScreen(page, file.start[1]);
    await page.mouse.click(x, y);
    await page.keyboard.press('Delete');
    await settle(page);
    const { pins, start } = await state(page);
    assert.equal(start.length, 2);
    assert.deepEqual(pins, [
      { dancer: 0, t: 0.5, at: [400, 100] },
      { dancer: 1, t: 0.75, at: [520, 380] },
    ]);
  });
});
