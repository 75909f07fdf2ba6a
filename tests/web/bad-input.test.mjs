// SPDX-License-Identifier: MIT
// Untrusted input: links and files that are truncated, not valid, too large, carry NaN or huge
// coordinates or too many dancers show a message in the status line and leave the last good
// choreography in place, with nothing thrown into the console; names are shown as text only.
import assert from 'node:assert/strict';
import { deflateRawSync } from 'node:zlib';
import { after, before, test } from 'node:test';

import { MAX_TEXT_BYTES } from '../../web/solver/samba.js';
import { fragmentOf, textOfFragment } from './fragments.mjs';
import { launch, mouseDrag, openApp, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const LIMIT = new RegExp(`larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`);
const points = (count) => JSON.stringify(Array.from({ length: count }, (_, i) => [i % 800, (i * 7) % 500]));
const good = JSON.stringify({ start: [[100, 100], [200, 120]], end: [[600, 300], [650, 380]] });

const badTexts = {
  'not JSON': { text: '{"start": [[1, 2]], "end": [[3, ', message: /it is not a SAMBA piece: its text is not JSON \(the first mistake is at byte 33\)/ },
  'NaN coordinates': { text: '{"start": [[NaN, 2]], "end": [[3, 4]]}', message: /its text is not JSON/ },
  'huge coordinates': { text: '{"start": [[1e300, 2]], "end": [[3, 4]]}', message: /dancer 1’s start place is wrong: out of range \(\|x\| <= 1e7\) \(start\[0\]\[0\]\)/ },
  'an infinite coordinate': { text: '{"start": [[1, 2]], "end": [[3, 1e999]]}', message: /dancer 1’s end place is wrong: not a finite number \(end\[0\]\[1\]\)/ },
  'more dancers than the limit': { text: `{"start": ${points(10001)}, "end": ${points(10001)}}`, message: /10,?000|dancers/ },
  'not a choreography': { text: '[1, 2, 3]', message: /./ },
  'over the size limit': { text: `{"start": [[1, 2]], "end": [[3, 4]]}${' '.repeat(MAX_TEXT_BYTES + 10)}`, message: LIMIT },
  'a name of 2000 characters': {
    text: JSON.stringify({ start: [[1, 2], [5, 6]], end: [[3, 4], [7, 8]], dancers: [{ name: 'Ana' }, { name: 'x'.repeat(2000) }] }),
    message: /dancers\[1\]\.name: at most 100 characters/,
  },
  'a name with a control character': {
    text: JSON.stringify({ start: [[1, 2]], end: [[3, 4]], dancers: [{ name: 'Ana\u001b[31m' }] }),
    message: /dancers\[0\]\.name: cannot hold control characters/,
  },
  'a roster longer than the dancers': {
    text: JSON.stringify({ start: [[1, 2], [5, 6]], end: [[3, 4], [7, 8]], dancers: [{ name: 'Ana' }, { name: 'Ben' }, { name: 'Cleo' }] }),
    message: /dancers has 3 entries, start has 2/,
  },
};

const validFragment = fragmentOf(good);
const badFragments = {
  truncated: { fragment: validFragment.slice(0, Math.floor(validFragment.length / 2)), message: /damaged or truncated/ },
  'not base64url': { fragment: '#c=<<not base64>>', message: /not base64url/ },
  'not deflate data': { fragment: '#c=' + Buffer.from('these bytes are not deflate data at all, no').toString('base64url'), message: /damaged or truncated/ },
  'decompressing past the size limit': { fragment: '#c=' + deflateRawSync(Buffer.alloc(3 * MAX_TEXT_BYTES, 32)).toString('base64url'), message: LIMIT },
  ...Object.fromEntries(
    Object.entries(badTexts)
      .filter(([name]) => name !== 'over the size limit')
      .map(([name, { text, message }]) => [name, { fragment: fragmentOf(text), message }]),
  ),
};

async function expectProblem(page, message) {
  await page.waitForFunction(() => document.getElementById('status').classList.contains('problem'));
  assert.match(await statusText(page), message);
}

async function clearStatus(page) {
  await page.evaluate(() => {
    const status = document.getElementById('status');
    status.textContent = '';
    status.classList.remove('problem');
  });
}

// The last good choreography: an example edited by a drag, so that "kept" cannot mean "reset".
async function editedApp() {
  const app = await openApp(session);
  const first = await state(app.page);
  await mouseDrag(app.page, first.end[0], [first.end[0][0] - 40, first.end[0][1] + 30]);
  return { ...app, good: await state(app.page), goodHash: await app.page.evaluate(() => location.hash) };
}

// The damaged link stays in the address bar, as it was pasted, so it can be seen and fixed; the next
// edit puts the kept piece (with the edit) back in the address.
async function expectDamagedLinkKept(page, fragment, goodHash, name) {
  const hash = await page.evaluate(() => location.hash);
  assert.notEqual(hash, goodHash, name);
  assert.equal(decodeURIComponent(hash), decodeURIComponent(fragment), name);
}

async function expectAddressFollowsNextEdit(page) {
  const kept = await state(page);
  await mouseDrag(page, kept.start[1], [kept.start[1][0] + 25, kept.start[1][1] - 15]);
  const edited = await state(page);
  assert.notDeepEqual(edited, kept);
  assert.deepEqual(JSON.parse(textOfFragment(await page.evaluate(() => location.hash))), edited);
  assert.doesNotMatch(await statusText(page), /cannot be opened/, 'the message went with the link');
}

test('a bad link opened in a running page is refused and the last good choreography kept', async () => {
  const { page, context, problems, good: kept, goodHash } = await editedApp();
  for (const [name, { fragment, message }] of Object.entries(badFragments)) {
    await clearStatus(page);
    await page.evaluate((hash) => {
      location.hash = hash;
    }, fragment);
    await expectProblem(page, message);
    await settle(page);
    assert.deepEqual(await state(page), kept, name);
    await expectDamagedLinkKept(page, fragment, goodHash, name);
  }
  assert.doesNotMatch(JSON.stringify(await state(page)), /null/);
  await expectAddressFollowsNextEdit(page);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a bad link opened in a new page shows the message and an example', async () => {
  for (const name of ['truncated', 'huge coordinates', 'more dancers than the limit']) {
    const { page, context, problems } = await openApp(session, { fragment: badFragments[name].fragment });
    await expectProblem(page, badFragments[name].message);
    const shown = await state(page);
    assert.ok(shown.start.length > 0 && shown.start.length < 100, name);
    assert.equal((await page.evaluate(() => window.sambaApp.result())).frames[0].length, shown.start.length);
    assert.deepEqual(problems, [], name);
    await context.close();
  }
});

test('a bad file is refused and the choreography kept', async () => {
  const { page, context, problems, good: kept } = await editedApp();
  for (const [name, { text, message }] of Object.entries(badTexts)) {
    await clearStatus(page);
    await page.setInputFiles('#open-file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await expectProblem(page, message);
    assert.match(await statusText(page), /cannot be opened/, name);
    await settle(page);
    assert.deepEqual(await state(page), kept, name);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('names are shown as text, never as HTML', async () => {
  const name = '<img src=x onerror="window.__injected = true">';
  const file = JSON.stringify({ start: [[300, 200], [400, 260]], end: [[500, 300], [560, 200]], dancers: [{ name, color: '' }, { name: '<b>bold</b>', color: '' }] });
  const { page, context, problems } = await openApp(session, { fragment: fragmentOf(file) });
  const [x, y] = await page.evaluate(() => window.sambaApp.toScreen(window.sambaApp.state().start[0]));
  await page.mouse.click(x, y);
  assert.equal(await page.inputValue('#roster-list .dancer:nth-child(1) .name'), name);
  await page.keyboard.press('Delete');
  await settle(page);
  assert.equal(await statusText(page), `Removed ${name} from the piece (Undo brings this dancer back).`);
  assert.equal(await page.locator('img, b').count(), 0);
  assert.equal(await page.evaluate(() => window.__injected), undefined);
  assert.deepEqual(problems, []);
  await context.close();
});

// Pins and key formations the validator refuses, each with a message naming the field.
const twoDancers = { start: [[100, 100], [200, 120]], end: [[600, 300], [650, 380]] };
const keyed = (t, at = [[300, 200], [400, 220]]) => ({ t, at });
const badPinsAndFormations = {
  'a pin on a dancer that does not exist': { extra: { pins: [{ dancer: 2, t: 0.5, at: [300, 200] }] }, message: /pins\[0\]\.dancer: no dancer 2/ },
  'a pin on a negative dancer': { extra: { pins: [{ dancer: -1, t: 0.5, at: [300, 200] }] }, message: /pins\[0\]\.dancer: no dancer -1/ },
  'a pin after the end': { extra: { pins: [{ dancer: 0, t: 1.5, at: [300, 200] }] }, message: /pins\[0\]\.t: must be in \(0, 1\)/ },
  'a pin at the start': { extra: { pins: [{ dancer: 1, t: 0, at: [300, 200] }] }, message: /pins\[0\]\.t: must be in \(0, 1\)/ },
  'a pin at a key formation’s time with another place': {
    extra: { formations: [keyed(0.5)], pins: [{ dancer: 1, t: 0.5, at: [410, 230] }] },
    message: /pins\[0\]: dancer 1 is pinned at t = 0\.5 where formations\[0\] places it elsewhere/,
  },
  'key formations out of order': { extra: { formations: [keyed(0.6), keyed(0.3)] }, message: /formations\[1\]\.t: must be after formations\[0\]\.t/ },
  'two key formations at one time': { extra: { formations: [keyed(0.4), keyed(0.4)] }, message: /formations\[1\]\.t: must be after formations\[0\]\.t/ },
  'a key formation with too few points': { extra: { formations: [keyed(0.5, [[300, 200]])] }, message: /formations\[0\]\.at has 1 points, start has 2/ },
  'a key formation with too many points': {
    extra: { formations: [keyed(0.5, [[300, 200], [1, 2], [3, 4]])] },
    message: /formations\[0\]\.at has 3 points, start has 2/,
  },
  'a key formation at the end': { extra: { formations: [keyed(1)] }, message: /formations\[0\]\.t: must be in \(0, 1\)/ },
};
const badKeyedTexts = Object.fromEntries(
  Object.entries(badPinsAndFormations).map(([name, { extra, message }]) => [name, { text: JSON.stringify({ ...twoDancers, ...extra }), message }]),
);

// The last good choreography has a pin and a key formation of its own, so "kept" keeps them too.
async function keyedApp() {
  const app = await openApp(session);
  const { page } = app;
  await page.selectOption('#example', 'figure-1b');
  await settle(page);
  await page.locator('#time').fill('400');
  await page.click('#add-formation');
  await settle(page);
  const from = await page.evaluate(() => window.sambaApp.positionAt(1, 0.7));
  await mouseDrag(page, from, [from[0] + 30, from[1] - 25]);
  const good = await state(page);
  assert.equal(good.pins.length, 1);
  assert.equal(good.formations.length, 1);
  return { ...app, good, goodHash: await page.evaluate(() => location.hash) };
}

test('a link with bad pins or key formations is refused, naming the field; the last good choreography kept', async () => {
  const { page, context, problems, good: kept, goodHash } = await keyedApp();
  for (const [name, { text, message }] of Object.entries(badKeyedTexts)) {
    await clearStatus(page);
    await page.evaluate((hash) => {
      location.hash = hash;
    }, fragmentOf(text));
    await expectProblem(page, message);
    assert.match(await statusText(page), /This link cannot be opened/, name);
    await settle(page);
    assert.deepEqual(await state(page), kept, name);
    await expectDamagedLinkKept(page, fragmentOf(text), goodHash, name);
    assert.equal(await page.locator('.keyframe').count(), 1, name);
  }
  await expectAddressFollowsNextEdit(page);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a file with bad pins or key formations is refused, naming the field; the choreography kept', async () => {
  const { page, context, problems, good: kept } = await keyedApp();
  for (const [name, { text, message }] of Object.entries(badKeyedTexts)) {
    await clearStatus(page);
    await page.setInputFiles('#open-file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await expectProblem(page, message);
    assert.match(await statusText(page), /This file cannot be opened/, name);
    await settle(page);
    assert.deepEqual(await state(page), kept, name);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('a new page opened on a link with bad pins or key formations shows the message and an example', async () => {
  for (const name of ['a pin on a dancer that does not exist', 'key formations out of order', 'a key formation with too few points']) {
    const { text, message } = badKeyedTexts[name];
    const { page, context, problems } = await openApp(session, { fragment: fragmentOf(text) });
    await expectProblem(page, message);
    const shown = await state(page);
    assert.ok(shown.start.length > 0, name);
    assert.equal((await page.evaluate(() => window.sambaApp.result())).frames[0].length, shown.start.length, name);
    assert.deepEqual(problems, [], name);
    await context.close();
  }
});
