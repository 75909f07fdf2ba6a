// SPDX-License-Identifier: MIT
// stage-fits.test.mjs: a stage that holds the piece. Choosing a stage fits the piece onto it (one
// undo step); New… and the arrange tools work in the stage's units and decide who goes where; every
// dancer off the stage is warned of, in the list and on the stage; the stage menu names the stage in
// use, and a field's hashes are chosen with it.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openFile, pixelAt, runApp, settle, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

// A piece made with New…, as a person makes one.
async function makeNew(page, count, start, end) {
  await page.click('#new');
  await page.fill('#new-count', String(count));
  await page.selectOption('#new-start', start);
  await page.selectOption('#new-end', end);
  await page.click('#new-create');
  await settle(page);
}

const box = ({ width, depth, scale, corner }) => ({ left: corner[0], top: corner[1], right: corner[0] + width * scale, bottom: corner[1] + depth * scale });
const everyPlace = (piece) => [...piece.start, ...piece.end, ...(piece.formations ?? []).flatMap((formation) => formation.at), ...piece.pins.map((pin) => pin.at)];
const onStage = (piece) => {
  const b = box(piece.stage);
  return everyPlace(piece).every(([x, y]) => x >= b.left && x <= b.right && y >= b.top && y <= b.bottom);
};
const gaps = (line) => line.slice(1).map((p, i) => Math.hypot(p[0] - line[i][0], p[1] - line[i][1]));
const checks = (page) => page.evaluate(() => window.sambaApp.checks());

// Finding 1: the 16-dancer line of New… overhung a 12 x 8 m stage by 3 m a side, unwarned.
test('choosing the dance stage fits a wide piece onto it, its shape kept, in one undo step', () =>
  withApp({}, async ({ page }) => {
    await makeNew(page, 16, 'line', 'circle');
    const made = await state(page);
    await page.selectOption('#stage-preset', 'dance');
    await settle(page);
    const fitted = await state(page);
    assert.deepEqual(fitted.stage, { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, hashes: 'college', corner: [0, 0] });
    assert.ok(onStage(fitted), 'every place on the 12 x 8 m stage');
    assert.equal((await checks(page)).offStage.length, 0, 'nobody off it, paths included');
    assert.match(await statusText(page), /^The piece is on the dance stage, 12 × 8 m, scaled to \d+% of its size to fit and centred/);
    // Its shape kept: every distance scaled by one factor, neighbours still over the spacing limit
    // (37.5 units: 0.75 m).
    const factor = gaps(fitted.start)[0] / gaps(made.start)[0];
    gaps(fitted.start).forEach((gap, i) => assert.ok(Math.abs(gap - factor * gaps(made.start)[i]) < 1e-9));
    assert.ok(gaps(fitted.start).every((gap) => gap > 37.5), `${gaps(fitted.start)[0]} units apart`);
    // Centred on the stage.
    const xs = fitted.start.map(([x]) => x);
    assert.ok(Math.abs((Math.min(...xs) + Math.max(...xs)) / 2 - 300) < 1e-9);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), made, 'one undo step');
  }));

// Finding 1: choosing the field after a piece made in metres blew it up six times.
test('a piece moved from a dance stage to the field keeps its size in metres; New… on the field stays on it', () =>
  withApp({}, async ({ page }) => {
    await makeNew(page, 8, 'line', 'circle');
    const inMetres = await state(page);
    const metresApart = gaps(inMetres.start)[0] / inMetres.stage.scale;
    await page.selectOption('#stage-preset', 'field');
    await settle(page);
    const onField = await state(page);
    assert.equal(onField.stage.unit, 'ft');
    const feetApart = gaps(onField.start)[0] / onField.stage.scale;
    assert.ok(Math.abs(feetApart * 0.3048 - metresApart) < 1e-9, `${metresApart} m became ${feetApart} ft`);
    assert.match(await statusText(page), /at its size and centred/);
    // New… now makes marchers on the field, two 22.5-inch steps apart, with the tempo in use.
    await page.fill('#tempo', '144');
    await page.press('#tempo', 'Enter');
    await settle(page);
    await makeNew(page, 48, 'block', 'line');
    const drill = await state(page);
    assert.deepEqual(drill.stage, onField.stage, 'the field kept');
    assert.equal(drill.timing.tempo, 144, 'the tempo kept');
    assert.ok(gaps([...drill.end].sort((a, b) => a[0] - b[0])).every((gap) => Math.abs(gap - 3.75 * 2.5) < 1e-9), 'a line 3.75 ft apart');
    assert.ok(onStage(drill));
    assert.equal(await page.inputValue('#stage-preset'), 'field', 'the menu names the field');
  }));

// Finding 1: Line on the whole selection made a 19 m line on a 12 m stage.
test('Line arranges on the stage in its units, or says it cannot', () =>
  withApp({}, async ({ page }) => {
    await page.selectOption('#stage-preset', 'dance');
    await settle(page);
    await makeNew(page, 16, 'block', 'circle');
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+a');
    await page.click('#arrange-line');
    await settle(page);
    const lined = await state(page);
    assert.ok(onStage(lined));
    assert.ok(gaps([...lined.start].sort((a, b) => a[0] - b[0])).every((gap) => gap >= 37.5), 'at least 0.75 m apart');
    assert.match(await statusText(page), /^Arranged 16 dancers in a line in the start, 0\.774 m apart\./);
    // A seventeenth dancer: 17 cannot stand 0.75 m apart across 12 m. Nothing moves.
    await page.click('#add-dancer');
    await settle(page);
    await page.locator('#stage').focus();
    await page.keyboard.press('Control+a');
    const seventeen = await state(page);
    await page.click('#arrange-line');
    assert.equal(await statusText(page), '17 dancers cannot be arranged in a line on this stage: a line of 17 dancers at least 0.75 m apart (the spacing limit) takes 12.4 m across, and the stage is 12 m wide. Choose a block, fewer dancers or a larger stage; nothing moved.');
    assert.deepEqual(await state(page), seventeen);
    // New… says so before it makes anything.
    await page.click('#new');
    await page.fill('#new-count', '17');
    await page.selectOption('#new-start', 'line');
    assert.match(await page.textContent('#new-fit'), /^This does not fit: a line of 17 dancers/);
    await page.click('#new-create');
    assert.equal(await page.isVisible('#new-dialog'), true, 'the dialog stays open');
    await page.keyboard.press('Escape');
    assert.deepEqual(await state(page), seventeen);
  }));

// Finding 2: New… made a line to a circle whose paths crossed, 30 pairs too close.
test('New… gives each dancer the end place of least travel: a line to a circle with nobody too close', () =>
  withApp({}, async ({ page }) => {
    await makeNew(page, 16, 'line', 'circle');
    assert.match(await statusText(page), /each given the end place of least travel/);
    const report = await checks(page);
    assert.equal(report.spacing.length, 0, 'nobody too close');
    assert.equal(report.offStage.length, 0);
    const { start, end } = await state(page);
    // The least travel: no two dancers would travel less by swapping their end places.
    const squared = (p, q) => (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2;
    for (let a = 0; a < 16; ++a)
      for (let b = a + 1; b < 16; ++b) assert.ok(squared(start[a], end[a]) + squared(start[b], end[b]) <= squared(start[a], end[b]) + squared(start[b], end[a]) + 1e-6, `${a} and ${b} would travel less swapped`);
  }));

test('a dancer off the stage is warned of in the list, in a performer’s words, and marked on the stage', () =>
  withApp({}, async ({ page }) => {
    // A 12 x 8 m stage; Ana ends 2 m past its right edge (stage left, the audience at the bottom).
    const piece = {
      start: [[200, 200], [400, 200]],
      end: [[700, 200], [400, 300]],
      dancers: [{ name: 'Ana' }, { name: 'Ben' }],
      settings: { motion: 'linear' },
      stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
    };
    await openFile(page, piece, 'off.json');
    assert.match(await page.textContent('#warning-summary'), /^1 off the stage, 0 too close, 0 too fast\./);
    const item = page.locator('#warning-list .warning.off-stage');
    assert.equal(await item.count(), 1);
    assert.equal(await item.textContent(), 'Ana: off the stage, 2.00 m past stage left, at 2-1 · 4.0 s');
    // On the stage: a red cross where she is farthest off.
    const [x, y] = await toScreen(page, [700, 200]);
    assert.deepEqual(await pixelAt(page, [x + 3, y + 3]), [208, 2, 27]);
    // Clicking it shows that time with her selected.
    await item.click();
    assert.deepEqual(await page.evaluate(() => [window.sambaApp.selection().dancers, window.sambaApp.selection().time]), [[0], 1]);
    // Back on the stage: the warning goes.
    await page.click('#go-end');
    await page.locator('#stage').focus();
    await page.click('#roster-list .mark >> nth=0');
    const held = await state(page);
    await page.locator('#stage').focus();
    for (let k = 0; k < 5; ++k) await page.keyboard.press('Shift+ArrowLeft');
    await settle(page);
    assert.equal((await state(page)).end[0][0], held.end[0][0] - 125);
    assert.equal(await page.locator('#warning-list .warning.off-stage').count(), 0);
  }));

// Finding 12: the menu always read "Stage…"; the field had college hashes only.
test('the stage menu names the stage in use, and a field’s hashes are chosen with it', () =>
  withApp({}, async ({ page }) => {
    assert.match(await page.locator('#stage-preset option:checked').textContent(), /^This piece’s stage, 16 × 9 m$/);
    await page.selectOption('#stage-preset', 'field-high-school');
    await settle(page);
    assert.equal(await page.locator('#stage-preset option:checked').textContent(), 'Football field, high-school hashes');
    const piece = await state(page);
    assert.equal(piece.stage.hashes, 'high-school');
    // A hash mark a yard past the 50-yard line (183 ft from the left end line, between yard lines),
    // 53 ft 4 in from the far sideline, and none at 60 ft.
    await page.click('#zoom-fit');
    const at = async (feet) => pixelAt(page, await toScreen(page, [183 * 2.5, feet * 2.5]));
    const floor = [251, 250, 247];
    assert.notDeepEqual(await at(53 + 1 / 3), floor, 'a high-school hash');
    assert.deepEqual(await at(60 + 1.5), floor, 'no college hash');
    // Reopened from its link, the same stage and menu.
    const link = await page.evaluate(async () => {
      await window.sambaApp.settled();
      return location.hash;
    });
    const other = await page.context().newPage();
    await other.goto(session.url + link);
    await settle(other);
    assert.equal(await other.locator('#stage-preset option:checked').textContent(), 'Football field, high-school hashes');
    await other.close();
  }));
