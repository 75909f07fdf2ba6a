// SPDX-License-Identifier: MIT
// Key formations: the timeline under the stage shows them as keyframes; a formation is added at the
// current time (a copy of the dancers' places there), selected to edit its places on the stage,
// retimed by dragging its keyframe (strictly in order, inside (0, 1)) and deleted. Playback runs
// through the whole dance and meets each formation at its time. Files and links without
// formations open as before.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { close, dancerRgb, launch, loadExample, markPixel, mouseDrag, near, placeAt, result, runApp, settle, state, statusText, toScreen } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const withApp = (options, body) => runApp(session, options, body);

const placesAt = (page, t) =>
  page.evaluate((time) => window.sambaApp.state().start.map((_, i) => window.sambaApp.positionAt(i, time)), t);
const selection = (page) => page.evaluate(() => window.sambaApp.selection());

async function setTime(page, t) {
  await page.locator('#time').fill(String(Math.round(t * 1000)));
  await settle(page);
}

// The page point of time t on the keyframe track.
async function trackPoint(page, t) {
  return page.evaluate((time) => {
    const track = document.getElementById('keyframes');
    const box = track.getBoundingClientRect();
    return [box.left + track.clientLeft + time * track.clientWidth, box.top + box.height / 2];
  }, t);
}

async function dragKeyframe(page, k, toTime) {
  const box = await page.locator('.keyframe').nth(k).boundingBox();
  const [x, y] = await trackPoint(page, toTime);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(x, y, { steps: 8 });
  await page.mouse.up();
  await settle(page);
}

async function addFormationAt(page, t) {
  await setTime(page, t);
  await page.click('#add-formation');
  await settle(page);
}

test('add a key formation at the current time: a copy of the dancers’ places there, shown as a keyframe', () =>
  withApp({}, async ({ page }) => {
    const before = await state(page);
    assert.equal(before.formations, undefined);
    assert.equal(await page.locator('.keyframe').count(), 0);
    await setTime(page, 0.4);
    const places = await placesAt(page, 0.4);
    await page.click('#add-formation');
    await settle(page);
    const { formations, start, end } = await state(page);
    assert.equal(formations.length, 1);
    assert.equal(formations[0].t, 0.4);
    assert.equal(formations[0].at.length, start.length);
    formations[0].at.forEach((point, i) => assert.ok(near(point, places[i], 1e-9), `dancer ${i}: ${point} vs ${places[i]}`));
    assert.deepEqual([start, end], [before.start, before.end]);
    assert.equal(await page.locator('.keyframe').count(), 1);
    assert.equal(await page.locator('.keyframe').first().getAttribute('aria-pressed'), 'true');
    assert.equal((await selection(page)).formation, 0, 'the new formation is being edited');
    assert.match(await statusText(page), /Added a key formation at t = 0\.40/);
    // The keyframe sits at its time along the track.
    const box = await page.locator('.keyframe').first().boundingBox();
    const [x] = await trackPoint(page, 0.4);
    assert.ok(close(box.x + box.width / 2, x, 1), `keyframe at ${box.x + box.width / 2}, t = 0.4 at ${x}`);
    // Adding again from that formation adds one halfway to the next (the end), never on top of it.
    await page.click('#add-formation');
    await settle(page);
    assert.deepEqual((await state(page)).formations.map(({ t }) => t), [0.4, 0.7]);
    assert.match(await statusText(page), /Added a key formation at t = 0\.70/);
    // Undo removes them, and the choreography is the old one again, with no `formations` field.
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), before);
    assert.equal(await page.locator('.keyframe').count(), 0);
  }));

test('a selected key formation shows its places on the stage; dragging one moves it there', () =>
  withApp({}, async ({ page }) => {
    await addFormationAt(page, 0.5);
    const added = await state(page);
    const from = added.formations[0].at[6];
    const to = [from[0] + 35, from[1] - 45];
    await mouseDrag(page, from, to);
    const edited = await state(page);
    assert.ok(near(edited.formations[0].at[6], to), `moved to ${edited.formations[0].at[6]}`);
    edited.formations[0].at.forEach((point, i) => {
      if (i !== 6) assert.deepEqual(point, added.formations[0].at[i]);
    });
    assert.deepEqual([edited.start, edited.end, edited.pins], [added.start, added.end, added.pins], 'only the formation moved');
    // The edited place is drawn as a triangle of the dancer's colour.
    assert.deepEqual(await markPixel(page, to, 'key'), await dancerRgb(page, 6));

    // An empty click unselects and stays in the formation; scrubbing away leaves it; clicking its
    // keyframe edits it again at its time.
    const [ex, ey] = await toScreen(page, [20, 20]);
    await page.mouse.click(ex, ey);
    assert.deepEqual((await selection(page)).dancers, []);
    assert.equal((await selection(page)).formation, 0);
    await setTime(page, 0.1);
    assert.equal((await selection(page)).formation, null);
    await page.locator('.keyframe').first().click();
    await settle(page);
    assert.equal((await selection(page)).formation, 0);
    assert.equal(await page.textContent('#time-label'), 't = 0.50');
    // One drag, one undo step.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.deepEqual(await state(page), added);
    assert.equal((await selection(page)).formation, 0, 'undo keeps the formation being edited');
  }));

test('retime a key formation by dragging its keyframe, kept strictly in order and inside (0, 1)', () =>
  withApp({}, async ({ page }) => {
    await addFormationAt(page, 0.3);
    await addFormationAt(page, 0.6);
    const two = await state(page);
    assert.deepEqual(two.formations.map(({ t }) => t), [0.3, 0.6]);

    await dragKeyframe(page, 0, 0.45);
    let times = (await state(page)).formations.map(({ t }) => t);
    assert.ok(close(times[0], 0.45, 0.006), `retimed to ${times[0]}`);
    assert.equal(times[1], 0.6);
    assert.deepEqual((await state(page)).formations[0].at, two.formations[0].at, 'retiming keeps the places');
    assert.equal(await page.textContent('#time-label'), `t = ${times[0].toFixed(2)}`);

    // Past its neighbour it stops just before it; past the end it stops just inside.
    await dragKeyframe(page, 0, 0.9);
    times = (await state(page)).formations.map(({ t }) => t);
    assert.ok(times[0] < times[1] && close(times[0], 0.599, 1e-9), `stopped at ${times[0]}`);
    await dragKeyframe(page, 1, 1.2);
    times = (await state(page)).formations.map(({ t }) => t);
    assert.ok(times[1] < 1 && close(times[1], 0.999, 1e-9), `stopped at ${times[1]}`);
    await dragKeyframe(page, 0, -0.3);
    times = (await state(page)).formations.map(({ t }) => t);
    assert.ok(times[0] > 0 && close(times[0], 0.001, 1e-9), `stopped at ${times[0]}`);
    assert.doesNotMatch((await page.locator('#status').getAttribute('class')) ?? '', /problem/);

    // Each drag is one undo step.
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.ok(close((await state(page)).formations[1].t, 0.999, 1e-9));
    assert.ok(close((await state(page)).formations[0].t, 0.599, 1e-9));
  }));

test('delete a key formation with the button and with the Delete key on its keyframe', () =>
  withApp({}, async ({ page }) => {
    const before = await state(page);
    await addFormationAt(page, 0.25);
    await addFormationAt(page, 0.75);
    await page.click('#delete-formation');
    await settle(page);
    assert.deepEqual((await state(page)).formations.map(({ t }) => t), [0.25]);
    assert.equal(await page.locator('.keyframe').count(), 1);
    assert.match(await statusText(page), /Deleted the key formation at t = 0\.75/);
    assert.equal(await page.isDisabled('#delete-formation'), true);
    // The pressed button is disabled now: the focus went to the keyframe left.
    assert.equal(await page.evaluate(() => document.activeElement.getAttribute('aria-label')), 'Key formation 1 at t = 0.250');

    await page.locator('.keyframe').first().focus();
    await page.keyboard.press('Delete');
    await settle(page);
    const after = await state(page);
    assert.equal(after.formations, undefined, 'no formations left: no field, as before');
    assert.equal(after.start.length, before.start.length, 'Delete on a keyframe deletes no dancer');
    assert.deepEqual(after, before);
  }));

test('deleting a dancer deletes its place in every formation; adding one adds its place', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1d');
    await addFormationAt(page, 0.3);
    await addFormationAt(page, 0.7);
    const three = await state(page);
    const [sx, sy] = await toScreen(page, three.start[1]);
    await page.mouse.click(sx, sy);
    await page.click('#delete');
    await settle(page);
    const two = await state(page);
    assert.equal(two.start.length, 2);
    two.formations.forEach((formation, k) => assert.deepEqual(formation.at, [three.formations[k].at[0], three.formations[k].at[2]]));

    const [x, y] = await toScreen(page, [400, 450]);
    await page.mouse.dblclick(x, y);
    await settle(page);
    const again = await state(page);
    assert.equal(again.start.length, 3);
    again.formations.forEach((formation, k) => {
      assert.equal(formation.at.length, 3);
      assert.deepEqual(formation.at.slice(0, 2), two.formations[k].at);
      // The new dancer stands where a straight walk from its start to its end is at that time.
      const [[x0, y0], [x1, y1]] = [again.start[2], again.end[2]];
      assert.ok(near(formation.at[2], [x0 + (x1 - x0) * formation.t, y0 + (y1 - y0) * formation.t], 1e-9));
    });
  }));

test('playback runs through the whole dance and meets each key formation at its time', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    const choreography = await state(page);
    assert.equal(choreography.formations.length, 1);
    const [{ t, at }] = choreography.formations;
    assert.equal(t, 0.5);
    assert.equal(await page.locator('.keyframe').count(), 1);

    // Playback goes from 0 to 1, through the formation's time, and stops at the end: the time at
    // every animation frame until it stops.
    await page.click('#play');
    const times = await page.evaluate(
      () =>
        new Promise((resolve) => {
          const seen = [];
          const step = () => {
            const { time, playing } = window.sambaApp.selection();
            seen.push(time);
            if (playing) requestAnimationFrame(step);
            else resolve(seen);
          };
          step();
        }),
    );
    assert.ok(times.some((time) => time > 0 && time < t) && times.some((time) => time > t && time < 1), `times ${times}`);
    assert.equal(times.at(-1), 1);

    // At the formation's time every dancer is at its place there, to drawing precision.
    const unit = await page.evaluate(() => window.sambaApp.toScreen([1, 0])[0] - window.sambaApp.toScreen([0, 0])[0]);
    const places = await placesAt(page, t);
    places.forEach((place, i) => assert.ok(near(place, at[i], 0.5 / unit), `dancer ${i} at ${place}, formation places it at ${at[i]}`));
    await setTime(page, t);
    for (let i = 0; i < at.length; ++i) assert.deepEqual(await markPixel(page, at[i], 'key'), await dancerRgb(page, i), `dancer ${i} drawn at its formation place`);
  }));

test('the formation is met at its time when it falls between frames, to 1e-9', () =>
  withApp({}, async ({ page }) => {
    await addFormationAt(page, 0.4);
    const from = (await state(page)).formations[0].at[3];
    await mouseDrag(page, from, [from[0] + 40, from[1] + 30]);
    const { formations, settings } = await state(page);
    assert.ok(!Number.isInteger(0.4 * (settings.frames + 1)), 't = 0.4 is between evenly spaced frames');
    const places = await placesAt(page, 0.4);
    places.forEach((place, i) => assert.ok(near(place, formations[0].at[i], 1e-9), `dancer ${i} at ${place}, formation at ${formations[0].at[i]}`));
    const computed = await result(page);
    if (computed.times) assert.equal(computed.times.length, computed.frames.length);
  }));

test('formations travel in the share link and in the saved file', async () => {
  let saved;
  let fragment;
  let text;
  await withApp({}, async ({ page }) => {
    await addFormationAt(page, 0.35);
    const from = (await state(page)).formations[0].at[0];
    await mouseDrag(page, from, [from[0] - 20.5, from[1] + 11.25]);
    saved = await state(page);
    fragment = await page.evaluate(() => location.hash);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
    text = await readFile(await download.path(), 'utf8');
    assert.deepEqual(JSON.parse(text).formations, saved.formations);
  });
  await withApp({ fragment }, async ({ page }) => {
    assert.equal(JSON.stringify(await state(page)), JSON.stringify(saved));
    assert.equal(await page.locator('.keyframe').count(), 1);
  });
  await withApp({}, async ({ page }) => {
    await page.setInputFiles('#open-file', { name: 'keyed.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await page.waitForFunction(() => /Opened keyed\.json/.test(document.getElementById('status').textContent));
    await settle(page);
    assert.equal(JSON.stringify(await state(page)), JSON.stringify(saved));
  });
});

test('old links and files without formations (or pins) open unchanged', async () => {
  // What the app wrote before formations existed: every field but `formations`.
  const old = {
    format: 'samba',
    version: 1,
    start: [[120, 300], [220, 260], [320, 330]],
    end: [[520, 160], [610, 250], [700, 170]],
    dancers: [{ name: 'Ana', color: '' }, { name: '', color: '#123456' }, { name: '', color: '' }],
    links: [[0, 1], [1, 2]],
    pins: [],
    settings: { motion: 'samba', frames: 30, radius: 150, spread: 8, schedule: 'halving', step: 0.5, maxPasses: 1000, tolerance: 1e-6 },
  };
  const minimal = { start: old.start, end: old.end };
  // Fields the file format gained later (the solver, keeping apart, the title) take their defaults.
  const opensAs = { ...old, title: '', settings: { ...old.settings, solver: 'steady', apart: false } };
  for (const text of [JSON.stringify(old), JSON.stringify(minimal)]) {
    await withApp({ fragment: fragmentOf(text) }, async ({ page }) => {
      const opened = await state(page);
      assert.equal('formations' in opened, false);
      assert.deepEqual(opened.pins, []);
      assert.deepEqual([opened.start, opened.end], [old.start, old.end]);
      if (text.includes('Ana')) assert.deepEqual(opened, opensAs);
      const computed = await result(page);
      assert.equal(computed.frames.length, opened.settings.frames + 2, 'f + 2 frames as before');
      // Without pins or formations the frames stay evenly spaced (when the result gives times at all).
      const f = opened.settings.frames;
      if (computed.times) computed.times.forEach((t, k) => assert.ok(close(t, k / (f + 1), 1e-15), `frame ${k} at ${t}`));
      assert.equal(await page.locator('.keyframe').count(), 0);
    });
  }
  await withApp({}, async ({ page }) => {
    await page.setInputFiles('#open-file', { name: 'old.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(old)) });
    await page.waitForFunction(() => /Opened old\.json/.test(document.getElementById('status').textContent));
    await settle(page);
    // A file without a title takes its name's.
    assert.deepEqual(await state(page), { ...opensAs, title: 'old' });
  });
});

test('the example of three formations: a line, a circle at t = 0.5, a V', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'line-circle-v');
    const { start, end, formations } = await state(page);
    const n = start.length;
    assert.ok(start.every(([, y]) => y === start[0][1]), 'a line');
    const center = formations[0].at.reduce(([sx, sy], [x, y]) => [sx + x / n, sy + y / n], [0, 0]);
    const radii = formations[0].at.map(([x, y]) => Math.hypot(x - center[0], y - center[1]));
    // Its places are kept to a millionth of a unit (state.js engineNeutral).
    assert.ok(radii.every((r) => close(r, radii[0], 2e-6)), 'a circle');
    const apex = end[(n - 1) / 2];
    assert.ok(end.every(([, y]) => y <= apex[1]), 'a V with its point lowest');
    assert.ok(await placeAt(page, 0, 0.25));
  }));

test('a focused keyframe is retimed with the arrow keys and deleted with Delete', () =>
  withApp({}, async ({ page }) => {
    await addFormationAt(page, 0.5);
    await page.locator('.keyframe').first().focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowLeft');
    await settle(page);
    assert.equal((await state(page)).formations[0].t, 0.51);
    assert.equal(await page.textContent('#time-label'), 't = 0.51');
    assert.equal(await page.evaluate(() => document.activeElement.classList.contains('keyframe')), true, 'the keyframe keeps the focus');
    await page.keyboard.press('Delete');
    await settle(page);
    assert.equal((await state(page)).formations, undefined);
    await page.keyboard.press('Control+z');
    await settle(page);
    assert.equal((await state(page)).formations[0].t, 0.51);
  }));

test('Add formation at the end of playback puts one halfway back, not on top of the end places', () =>
  withApp({}, async ({ page }) => {
    await loadExample(page, 'figure-1c');
    await page.click('#play');
    await page.waitForFunction(() => !window.sambaApp.selection().playing);
    assert.equal((await selection(page)).time, 1);
    const places = await placesAt(page, 0.5);
    await page.click('#add-formation');
    await settle(page);
    const { formations, end } = await state(page);
    assert.deepEqual(formations.map(({ t }) => t), [0.5]);
    formations[0].at.forEach((point, i) => {
      assert.ok(near(point, places[i], 1e-9), 'a copy of the places at t = 0.5');
      assert.ok(Math.hypot(point[0] - end[i][0], point[1] - end[i][1]) > 50, 'away from the end places');
    });
    assert.equal((await selection(page)).formation, 0);
  }));
