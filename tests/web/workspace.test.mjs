// SPDX-License-Identifier: MIT
// The choreographer's workspace: a piece made from scratch on a 12 x 8 m stage at 120 bpm with
// formations at counts 1, 9, 17 and 25 plays in 12 s of real time with the count shown; the stage
// and timing round-trip through a file; a bad tempo is refused with the core's message; the number
// fields stop at the core's bounds.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { createSolver } from '../../web/solver/samba.js';
import { launch, openFile, runApp, selection, settle, state, statusText } from './harness.mjs';

const { limits } = (await createSolver({ wasmBinary: readFileSync(new URL('../../web/wasm/samba-core.wasm', import.meta.url)) })).rules;

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

async function typeInto(page, selector, text, key = 'Tab') {
  await page.click(selector);
  await page.fill(selector, '');
  await page.keyboard.type(text);
  await page.keyboard.press(key);
}

test('from scratch on a 12 x 8 m stage at 120 bpm, four formations at counts 1, 9, 17, 25 play in 12 s', () =>
  runApp(session, {}, async ({ page }) => {
    await page.click('#new');
    await page.fill('#new-count', '6');
    await page.click('#new-create');
    await settle(page);
    await page.selectOption('#stage-preset', 'dance');
    await settle(page);
    assert.equal(await page.textContent('#stage-size'), '12 × 8 m, audience at the bottom');
    const stage = (await state(page)).stage;
    assert.deepEqual([stage.width, stage.depth, stage.unit, stage.audience], [12, 8, 'm', 'bottom']);

    await typeInto(page, '#tempo', '120');
    await typeInto(page, '#counts', '24');
    await settle(page);
    assert.match(await statusText(page), /24 counts at 120 beats per minute: the piece lasts 12\.0 s/);
    await page.click('#snap-counts');
    for (const count of ['9', '3-1']) {
      await typeInto(page, '#go-count', count, 'Enter');
      await page.click('#add-formation');
      await settle(page);
    }
    const piece = await state(page);
    assert.deepEqual(piece.formations.map(({ t }) => 1 + t * piece.timing.counts), [9, 17], 'key formations at counts 9 and 17');
    assert.deepEqual(piece.timing, { tempo: 120, counts: 24, offset: 0, audio: '' });

    await page.click('#go-start');
    assert.equal(await page.textContent('#count-label'), '1-1 · 0.0 s');
    const began = Date.now();
    await page.click('#play');
    const seen = new Set();
    while ((await selection(page)).playing) {
      seen.add((await page.textContent('#count-label')).split(' · ')[0]);
      await page.waitForTimeout(200);
    }
    const seconds = (Date.now() - began) / 1000;
    assert.ok(seconds > 11.8 && seconds < 12.8, `played in ${seconds} s`);
    assert.equal(await page.textContent('#count-label'), '4-1 · 12.0 s', 'the end is count 25: eight 4, count 1');
    for (const count of ['1-5', '2-1', '2-5', '3-1', '3-5']) assert.ok(seen.has(count), `count ${count} shown while playing (${[...seen]})`);
  }));

test('stage, timing and roster round-trip through a file; a bad tempo keeps the piece', () =>
  runApp(session, {}, async ({ page }) => {
    const piece = {
      start: [[0, 0], [150, 0], [300, 0]],
      end: [[0, 200], [150, 200], [300, 200]],
      dancers: [{ name: 'Ana', color: '#d33' }, { name: 'Bo', color: '' }, { name: 'Cy', color: '#123456' }],
      stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, corner: [-300, -100], hashes: 'college' },
      timing: { tempo: 96, counts: 32, offset: 1.25, audio: 'song.ogg' },
      limits: { spacing: 1, speed: 2.5, acceleration: 3 },
    };
    await openFile(page, piece, 'field.json');
    assert.equal(await page.textContent('#stage-size'), '360 × 160 ft, audience at the bottom');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
    const saved = JSON.parse(await readFile(await download.path(), 'utf8'));
    for (const field of ['stage', 'timing', 'limits', 'dancers', 'start', 'end']) assert.deepEqual(saved[field], piece[field], field);

    const before = await state(page);
    await typeInto(page, '#tempo', '1000');
    assert.equal(await statusText(page), 'Tempo must be 20 to 400 bpm: it stays at 96.');
    assert.equal(await page.inputValue('#tempo'), '96');
    assert.deepEqual(await state(page), before);
    await typeInto(page, '#go-count', '99-9', 'Enter');
    assert.equal(await statusText(page), '“99-9” is not a count of this piece: its 32 counts are 1 to 32 (1-1 to 4-8) and it ends on count 33 (5-1).');
    // The Enter that ends an input method's composition is the method's; the Enter after goes.
    await page.fill('#go-count', '5');
    await page.locator('#go-count').dispatchEvent('keydown', { key: 'Enter', isComposing: true, bubbles: true, cancelable: true });
    assert.equal(await page.textContent('#count-label'), '1-1 · 0.0 s');
    await page.press('#go-count', 'Enter');
    assert.match(await page.textContent('#count-label'), /^1-5 · /);
  }));

test('a file from before stages opens on the stage that fits it, with the whole piece in view', () =>
  runApp(session, {}, async ({ page }) => {
    // A 400-unit dance: fitted in whole metres at 50 units to the metre with a metre to spare.
    await openFile(page, { start: [[0, 0], [400, 0]], end: [[0, 400], [400, 400]] }, 'old.json');
    assert.equal(await page.textContent('#stage-size'), '10 × 10 m, audience at the bottom');
    const view = await page.evaluate(() => window.sambaApp.view());
    const canvas = await page.locator('#stage').boundingBox();
    // The 10 m (500 units) stage fills the canvas's height or width, not a quarter of it.
    assert.ok(500 * view.scale > 0.8 * Math.min(canvas.width, canvas.height), `scale ${view.scale}`);
  }));

test('the number fields stop where the core does: the arrow keys go no further than its bounds', () =>
  runApp(session, {}, async ({ page }) => {
    const bounds = {
      '#tempo': [String(limits.minTempo), String(limits.maxTempo)],
      '#counts': ['1', String(limits.maxCounts)],
      '#audio-offset': [String(-limits.maxOffset), String(limits.maxOffset)],
      '#frames': ['1', String(limits.maxFrames)],
      '#spread': ['1', String(limits.maxSpread)],
      '#new-count': ['1', String(limits.maxDancers)],
    };
    for (const [selector, [min, max]] of Object.entries(bounds))
      assert.deepEqual(await page.$eval(selector, (input) => [input.min, input.max]), [min, max], selector);
    for (const [selector, most] of [['#spacing-limit', limits.maxSpacing], ['#speed-limit', limits.maxSpeed], ['#acceleration-limit', limits.maxAcceleration]])
      assert.equal(await page.$eval(selector, (input) => input.max), String(most), selector);
    assert.equal(await page.locator('#roster-list .name').first().evaluate((input) => input.maxLength), limits.maxNameCharacters);

    // A person at the top of the tempo's range presses the up arrow, at the bottom the down arrow.
    for (const [typed, key] of [[limits.maxTempo, 'ArrowUp'], [limits.minTempo, 'ArrowDown']]) {
      await page.fill('#tempo', String(typed));
      await page.press('#tempo', key);
      assert.equal(await page.inputValue('#tempo'), String(typed), `${key} at ${typed}`);
      await page.press('#tempo', 'Tab');
      await settle(page);
      assert.equal((await state(page)).timing.tempo, typed, 'the tempo taken');
    }
  }));
