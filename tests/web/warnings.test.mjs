// SPDX-License-Identifier: MIT
// Spacing, speed and acceleration warnings: a pair that passes closer than the limit, a dancer who
// runs too fast and one who turns too sharply are listed with names and times, clicking one shows that time with those dancers selected,
// each is marked on the stage and the timeline, the limits are set by typing, and the app's checks
// are the ones `samba-choreo check` prints for the same file; at phone width all of it is in reach.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { cliCheck, launch, mouseDrag, openFile, pixelAt, runApp, selection, settle, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// On a 12 x 18 m stage (50 units to the metre), 8 counts at 120 bpm (4 s), in straight lines: Ana
// and Bo cross 20 units (0.4 m) apart halfway (2 s, count 1-5); Cy runs 800 units (16 m) in 4 s.
// Dancers closer than 3 m are warned of (a ring 3 m across, wider than the marks, shows it).
const CROSSING = {
  start: [[0, 0], [200, 20], [500, 0]],
  end: [[200, 0], [0, 20], [500, 800]],
  dancers: [{ name: 'Ana' }, { name: 'Bo' }, { name: 'Cy' }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 18 },
  timing: { tempo: 120, counts: 8 },
  limits: { spacing: 3 },
};

test('a pair too close and a dancer too fast are listed, marked and shown when clicked; the tool agrees', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    const items = page.locator('#warning-list .warning');
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 2);
    // Where they pass: 2 m from the left edge as the audience sees it, at the back: upstage right.
    assert.equal(await items.nth(0).textContent(), 'Ana and Bo: 0.40 m apart at 1-5 · 2.0 s, upstage right');
    assert.match(await items.nth(1).textContent(), /^Cy: 4\.00 m\/s \(2\.00 m a count\) at \d-\d · \d\.\d s, (upstage|stage|downstage) left$/);
    assert.equal(await page.textContent('#warning-summary'), '1 too close, 1 too fast.');
    // One tick per warning on the timeline, at its time.
    const track = await page.locator('#keyframes').boundingBox();
    const tick = await page.locator('#keyframes .warning-mark').nth(0).boundingBox();
    assert.equal(await page.locator('#keyframes .warning-mark').count(), 2);
    assert.ok(Math.abs(tick.x + tick.width / 2 - (track.x + track.width / 2)) < 3, 'the pair’s tick is halfway along');

    // The same file through the tool: the same checks, bit for bit.
    const cli = await cliCheck(CROSSING);
    assert.equal(cli.status, 1, 'a broken limit exits 1');
    assert.deepEqual(await page.evaluate(() => window.sambaApp.checks()), cli.out);

    await items.nth(0).click();
    await settle(page);
    const shown = await selection(page);
    assert.deepEqual(shown.dancers, [0, 1]);
    assert.ok(Math.abs(shown.time - 0.5) < 1e-9, `the time of the closest approach: ${shown.time}`);
    // A red ring about the pair's midpoint (100, 10), of the limit's diameter (3 m = 150 units).
    const unit = (await toScreen(page, [1, 0]))[0] - (await toScreen(page, [0, 0]))[0];
    const [cx, cy] = await toScreen(page, [100, 10]);
    const [r, g, b] = await pixelAt(page, [cx - 75 * unit, cy]);
    assert.ok(r > 150 && g < 110 && b < 110, `red on the ring: ${[r, g, b]}`);

    // Each tick says its warning on hover, and a click on it (3 px beside its line) shows that
    // warning: Cy's, his alone selected, at the tick's time.
    const speedTick = page.locator('#keyframes .warning-mark').nth(1);
    assert.equal(await speedTick.getAttribute('title'), await items.nth(1).textContent());
    const box = await speedTick.boundingBox();
    await page.mouse.click(box.x + box.width / 2 + 3, box.y + box.height / 2);
    await settle(page);
    const picked = await selection(page);
    assert.deepEqual(picked.dancers, [2], 'the tick’s dancer is selected');
    const along = (box.x + box.width / 2 - track.x) / track.width;
    assert.ok(Math.abs(picked.time - along) < 3 / track.width, `at the tick’s time: ${picked.time} against ${along}`);
  }));

// A drag is checked once it ends: checks of the places it passes through would be stale before they
// came (a crowd's take seconds). Cy's end dragged from 16 m to 2 m away: the warning of his speed
// stays listed while the mouse is held, and goes when it is let go.
test('a drag is checked when it ends, not on the way', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 2);
    await page.getByRole('button', { name: 'End', exact: true }).click();
    await mouseDrag(page, CROSSING.end[2], [500, 100], {
      whileDragging: async () => {
        await page.waitForFunction(() => window.sambaApp.result()?.frames.at(-1)[2][1] < 200, null, { timeout: 10000 });
        await page.waitForTimeout(500);
        assert.equal(await page.textContent('#warning-summary'), '1 too close, 1 too fast.', 'the paths follow the drag, the list waits');
      },
    });
    assert.equal(await page.textContent('#warning-summary'), '1 too close, 0 too fast.');
    assert.equal(await page.locator('#warning-list .warning').count(), 1);
  }));

// Ana walks right at 1 m/s, turns at the key formation halfway (2 s, count 1-5) and walks down at
// 1 m/s, frames 0.5 s apart: a change of sqrt(2) m/s over 0.5 s, 2.83 m/s², over a 2.5 m/s² limit.
test('a dancer accelerating more than the limit is listed and shown when clicked; the tool agrees', () =>
  runApp(session, {}, async ({ page }) => {
    const turn = {
      start: [[100, 100], [500, 300]],
      end: [[200, 200], [500, 300]],
      formations: [{ t: 0.5, at: [[200, 100], [500, 300]] }],
      dancers: [{ name: 'Ana' }, { name: 'Bo' }],
      settings: { motion: 'linear', frames: 7 },
      stage: { width: 12, depth: 8 },
      limits: { acceleration: 2.5 },
    };
    await openFile(page, turn, 'turn.json');
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 1);
    assert.equal(await page.textContent('#warning-summary'), '0 too close, 0 too fast, 1 accelerating too hard.');
    const item = page.locator('#warning-list .warning.acceleration');
    assert.match(await item.textContent(), /^Ana: 2\.83 m\/s² at 1-5 · 2\.0 s, /);
    await item.click();
    await settle(page);
    const shown = await selection(page);
    assert.deepEqual(shown.dancers, [0]);
    assert.equal(shown.time, 0.5);
    const cli = await cliCheck(turn);
    assert.equal(cli.status, 1);
    assert.deepEqual(await page.evaluate(() => window.sambaApp.checks()), cli.out);
  }));

test('the limits are typed in; a bad one is refused with the core’s message and the piece kept', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 2);
    // Raise the speed limit past Cy's 4 m/s: only the pair is left.
    await page.click('#speed-limit');
    await page.fill('#speed-limit', '');
    await page.keyboard.type('4.5');
    await page.keyboard.press('Tab');
    await settle(page);
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 1);
    assert.equal((await state(page)).limits.speed, 4.5);
    assert.match(await statusText(page), /faster than 4\.5 m\/s/);
    // 0.3 m apart is not too close for Ana and Bo at 0.4 m.
    await page.click('#spacing-limit');
    await page.fill('#spacing-limit', '');
    await page.keyboard.type('0.3');
    await page.keyboard.press('Enter');
    await settle(page);
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 0);
    assert.match(await page.textContent('#warning-summary'), /^No pair closer than 0\.3 m, nobody faster than 4\.5 m\/s or accelerating more than 4 m\/s², everyone on the stage \(fastest: 4\.00 m\/s\)\.$/);
    const before = await state(page);
    await page.fill('#spacing-limit', '0');
    await page.keyboard.press('Enter');
    assert.equal(await statusText(page), 'The spacing limit (closer than) must be more than 0 and at most 1,000 m: it stays at 0.3.');
    assert.equal(await page.inputValue('#spacing-limit'), '0.3');
    assert.deepEqual(await state(page), before);
  }));

test('at phone width (390 px) the timeline, the warnings and the exports are in reach and work', () =>
  runApp(session, { contextOptions: { viewport: { width: 390, height: 844 }, hasTouch: true } }, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    await page.waitForFunction(() => document.querySelectorAll('#warning-list .warning').length === 2);
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= 390, `nothing wider than the phone (${width} px)`);
    for (const selector of ['#count-label', '#keyframes', '#tempo', '#warning-list .warning', '#export-csv', '#export-cues']) {
      const box = await page.locator(selector).first().boundingBox();
      assert.ok(box && box.x >= 0 && box.x + box.width <= 390 && box.width > 0, `${selector} inside the phone's width: ${JSON.stringify(box)}`);
    }
    await page.locator('#warning-list .warning').first().tap();
    await settle(page);
    assert.deepEqual((await selection(page)).dancers, [0, 1]);
    assert.match(await page.textContent('#count-label'), /^1-5 · 2\.0 s$/);
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export-csv').tap()]);
    assert.equal(download.suggestedFilename(), 'crossing-places.csv');
  }));

// A block of 20 x 20 dancers 0.2 m apart (10 units at 50 to the metre) walks 2 m forward together:
// every pair whose offset (dx, dy) in places has 0.2 sqrt(dx^2 + dy^2) < 0.75 m is too close the
// whole time, thousands of pairs. They are all counted; the list and the timeline show the first
// hundred, and the page stays responsive (the checks run in a worker).
test('a block packed tighter than the limit: every pair counted, the first hundred listed', () =>
  runApp(session, {}, async ({ page }) => {
    const side = 20;
    const start = [];
    for (let r = 0; r < side; ++r) for (let c = 0; c < side; ++c) start.push([100 + 10 * c, 100 + 10 * r]);
    const block = {
      start,
      end: start.map(([x, y]) => [x, y + 100]),
      links: [],
      settings: { motion: 'linear' },
      stage: { width: 12, depth: 8 },
      timing: { tempo: 120, counts: 8 },
    };
    let pairs = 0;
    for (let dy = 0; dy < side; ++dy)
      for (let dx = -(side - 1); dx < side; ++dx) {
        if (dy === 0 && dx <= 0) continue;
        if (0.2 * Math.hypot(dx, dy) < 0.75) pairs += (side - Math.abs(dx)) * (side - dy);
      }
    await openFile(page, block, 'block.json');
    assert.equal(await page.textContent('#warning-summary'), `${pairs} too close, 0 too fast. The first 100 of each are listed.`);
    assert.equal(await page.locator('#warning-list .warning').count(), 100);
    assert.equal(await page.locator('#keyframes .warning-mark').count(), 100);
    assert.equal((await page.evaluate(() => window.sambaApp.checks())).spacing.length, 100);
  }));
