// SPDX-License-Identifier: MIT
// The proof line: whether every pair stays at least the spacing limit apart all dance long, the
// closest pair a button that shows them, the straight lines' closest approach beside the steadied
// paths' (one click on Straight lines / Steadied to compare), the held places that forbid it named,
// updated after a drag, the same as `samba-choreo check` says; the drone area's limits and the
// acceleration limit typed in.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { animationFrames, cliCheck, launch, mouseDrag, openFile, runApp, selection, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// On a 12 x 18 m stage (50 units to the metre), 8 counts at 120 bpm (4 s), in straight lines: Ana
// and Bo cross 20 units (0.4 m) apart halfway (2 s, count 1-5), 0.35 m under the 0.75 m limit; Cy
// stands far off.
const CROSSING = {
  start: [[0, 0], [200, 20], [500, 0]],
  end: [[200, 0], [0, 20], [500, 400]],
  dancers: [{ name: 'Ana' }, { name: 'Bo' }, { name: 'Cy' }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 18 },
  timing: { tempo: 120, counts: 8 },
};

const proofLine = (page) => page.textContent('#proof');
const pageProof = (page) => page.evaluate(() => window.sambaApp.checks()?.proof ?? null);

test('the proof line names the closest pair, a click shows them, and Steadied shows the straight lines beside', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelector('#proof').textContent !== '');
    assert.equal(await proofLine(page), 'Not apart: 0.35 m under the 0.75 m limit. Closest: Ana and Bo: 0.40 m apart at 1-5 · 2.0 s These are the straight lines: choose Steadied to compare.');
    assert.ok(await page.locator('#proof').evaluate((line) => line.classList.contains('broken')));

    await page.locator('#proof').getByRole('button', { name: 'Ana and Bo: 0.40 m apart at 1-5 · 2.0 s' }).click();
    await settle(page);
    const shown = await selection(page);
    assert.deepEqual(shown.dancers, [0, 1]);
    assert.ok(Math.abs(shown.time - 0.5) < 1e-9, `the time of the closest approach: ${shown.time}`);

    // One click to the steadied paths: their closest approach, with the straight lines' beside it.
    await page.getByRole('radio', { name: 'Steadied' }).click();
    await page.waitForFunction(() => /Straight lines: 0\.40 m\.$/.test(document.querySelector('#proof').textContent));
    const steadied = await cliCheck(await state(page));
    assert.deepEqual(await pageProof(page), steadied.out.proof, 'the page’s proof is the tool’s');
    const { closest } = steadied.out.proof;
    assert.match(await proofLine(page), new RegExp(`^(Not apart|Apart): .*${closest.distance.toFixed(2)} m`));
    assert.equal(steadied.status === 0, steadied.out.proof.kept && steadied.out.spacing.length === 0 && steadied.out.speed.length === 0 && steadied.out.acceleration.length === 0);

    // And back to the straight lines in one click: the steadied paths' closest approach beside them.
    await page.getByRole('radio', { name: 'Straight lines' }).click();
    await page.waitForFunction(() => document.querySelector('#proof').textContent.includes('These are the straight lines; steadied: '));
    assert.equal((await state(page)).settings.motion, 'linear');
    const names = closest.dancers[0] === 0 && closest.dancers[1] === 1 ? '' : ', [A-Za-z]+ and [A-Za-z]+';
    assert.match(await proofLine(page), new RegExp(`^Not apart: 0\\.35 m under the 0\\.75 m limit\\. Closest: Ana and Bo: 0\\.40 m apart at 1-5 · 2\\.0 s These are the straight lines; steadied: ${closest.distance.toFixed(2)} m${names}\\.$`));
    // A piece changed while drawn straight: its steadied paths are not known yet.
    await page.fill('#spacing-limit', '0.5');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.querySelector('#proof').textContent.endsWith('These are the straight lines: choose Steadied to compare.'));
  }));

// The paths drawn stay the straight lines' until the steadied ones come: the line must not give
// the straight lines' closest approach as the steadied paths'.
test('while the steadied paths are computed the proof line still speaks of the straight lines drawn', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelector('#proof').textContent !== '');
    const straight = await proofLine(page);
    const checked = await pageProof(page);
    await page.evaluate(() => window.sambaApp.forceSolverFault('hang'));
    await page.getByRole('radio', { name: 'Steadied' }).click();
    await animationFrames(page, 10);
    assert.notEqual((await state(page)).settings.motion, 'linear');
    assert.equal(await proofLine(page), straight);
    assert.deepEqual(await pageProof(page), checked);
  }));

test('places held closer than the limit are named as what forbids it, and a click shows them', () =>
  runApp(session, {}, async ({ page }) => {
    // Ana and Bo end 15 units (0.3 m) apart: in straight lines they come closer and closer to the
    // end (Bo - Ana = (200 - 185 t, 20 - 20 t)), 0.30 m apart there too.
    const held = { ...CROSSING, end: [[200, 0], [215, 0], [500, 400]], settings: {} };
    await openFile(page, held, 'held.json');
    await page.waitForFunction(() => document.querySelector('#proof').textContent.includes('forbid'));
    assert.match(await proofLine(page), /^Not apart: 0\.\d\d m under the 0\.75 m limit\. Closest: Ana and Bo: 0\.\d\d m apart at .* Straight lines: 0\.30 m\. The places held forbid it: Ana and Bo: 0\.30 m apart at the end$/);
    assert.notEqual((await selection(page)).time, 1);
    await page.locator('#proof').getByRole('button', { name: 'Ana and Bo: 0.30 m apart at the end' }).click();
    await settle(page);
    const shown = await selection(page);
    assert.deepEqual(shown.dancers, [0, 1]);
    assert.equal(shown.time, 1);
    const cli = await cliCheck(held);
    assert.equal(cli.status, 1);
    assert.deepEqual(await pageProof(page), cli.out.proof);
  }));

test('a drag that brings two dancers together updates the proof line to the tool’s figures', () =>
  runApp(session, {}, async ({ page }) => {
    // Apart at first: Bo walks down to 2 m beside Ana's end, Ana no nearer than 1.86 m (93 units at
    // t = 0.83).
    const apart = { ...CROSSING, end: [[200, 0], [200, 100], [500, 400]] };
    await openFile(page, apart, 'apart.json');
    await page.waitForFunction(() => document.querySelector('#proof').textContent.startsWith('Apart: every pair at least 0.75 m apart all dance long, by 1.1'));
    assert.deepEqual(await pageProof(page), (await cliCheck(apart)).out.proof);
    // Bo's end dragged onto Ana's path: they end 0.2 m apart.
    await page.getByRole('button', { name: 'End', exact: true }).click();
    await mouseDrag(page, [200, 100], [210, 0]);
    await settle(page);
    await page.waitForFunction(() => document.querySelector('#proof').textContent.startsWith('Not apart: '));
    const cli = await cliCheck(await state(page));
    assert.deepEqual(await pageProof(page), cli.out.proof);
    assert.equal(cli.status, 1);
    assert.match(await proofLine(page), new RegExp(`Closest: Ana and Bo: ${cli.out.proof.closest.distance.toFixed(2)} m apart`));
  }));

test('the drone area checks against 3 m, 10 m/s and 4 m/s²; a stage puts a performer’s limits back; the acceleration limit is typed in', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelector('#proof').textContent !== '');
    await page.selectOption('#stage-preset', 'drones');
    await settle(page);
    assert.deepEqual((await state(page)).limits, { spacing: 3, speed: 10, acceleration: 4 });
    assert.equal(await page.inputValue('#spacing-limit'), '3');
    assert.equal(await page.inputValue('#speed-limit'), '10');
    assert.equal(await page.inputValue('#acceleration-limit'), '4');
    await page.waitForFunction(() => document.querySelector('#proof').textContent.includes('under the 3 m limit'));
    await page.selectOption('#stage-preset', 'field');
    await settle(page);
    assert.deepEqual((await state(page)).limits, { spacing: 0.75, speed: 3, acceleration: 4 });

    const before = await state(page);
    for (const typed of ['0', '-4', '1000000', '']) {
      await page.fill('#acceleration-limit', typed);
      await page.keyboard.press('Enter');
      assert.equal(await statusText(page), 'The acceleration limit (accelerating more than) must be more than 0 and at most 100,000 m/s²: it stays at 4.', `typed ${JSON.stringify(typed)}`);
      assert.equal(await page.inputValue('#acceleration-limit'), '4');
      assert.deepEqual(await state(page), before);
    }
    await page.click('#acceleration-limit');
    await page.fill('#acceleration-limit', '');
    await page.keyboard.type('2.5');
    await page.keyboard.press('Tab');
    await settle(page);
    assert.equal((await state(page)).limits.acceleration, 2.5);
    assert.match(await statusText(page), /accelerating more than 2\.5 m\/s²/);
  }));
