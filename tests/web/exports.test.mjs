// SPDX-License-Identifier: MIT
// Exports, each produced by clicking its button and then checked: the CSV holds dancers x counts rows
// with the places in metres from the centre line and the front; the SVG and the PNG decode and show
// the paths (elements, pixels); the cue sheets have one page per dancer with the right places.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// A 12 x 8 m stage from (0, 0) to (600, 400) file units, centre line at x = 300, the front at
// y = 400; in straight lines over 8 counts at 120 bpm (4 s): Ana from (100, 100) to (500, 100), Bo
// from (100, 300) to (500, 300), Cy standing at (300, 200).
const PIECE = {
  start: [[100, 100], [100, 300], [300, 200]],
  end: [[500, 100], [500, 300], [300, 200]],
  dancers: [{ name: 'Ana', color: '#dd3333' }, { name: '=Bo, "B"', color: '#3333dd' }, { name: 'Cy', color: '#33aa33' }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
  timing: { tempo: 120, counts: 8 },
};

async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

const close = (a, b, tolerance = 1e-6) => Math.abs(a - b) <= tolerance;

test('CSV: every dancer at every count, across the centre line and from the front', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'three.json');
    const { name, bytes } = await downloadOf(page, '#export-csv');
    assert.equal(name, 'three-places.csv');
    const lines = bytes.toString('utf8').trimEnd().split('\n');
    assert.equal(lines[0], 'dancer,name,count,eight,seconds,across_m,from_front_m,side,area,x,y');
    assert.equal(lines.length, 1 + 3 * 9, 'a header and 3 dancers x 9 counts');
    const rows = lines.slice(1).map((line) => line.match(/("([^"]|"")*"|[^,]+)/gu));
    // Ana at count 1 is 4 m left of the centre line as the audience sees it (her right: stage
    // right), 6 m from the front (2 m from the back: upstage); at count 5, on the centre line.
    assert.deepEqual(rows[0].slice(0, 9), ['1', '"Ana"', '1', '"1-1"', '0', '-4', '6', '"4 m stage right"', '"upstage right"']);
    assert.ok(close(Number(rows[4][5]), 0, 1e-3) && close(Number(rows[4][6]), 6, 1e-3), `Ana at count 5: ${rows[4]}`);
    assert.deepEqual(rows[4].slice(7, 9), ['"on the centre line"', '"upstage centre"']);
    assert.deepEqual(rows[8].slice(2, 9), ['9', '"2-1"', '4', '4', '6', '"4 m stage left"', '"upstage left"']);
    // Cy stands in the middle of the stage.
    assert.deepEqual(rows[2 * 9].slice(7, 9), ['"on the centre line"', '"centre stage"']);
    // A name a spreadsheet would take for a formula is written as text.
    assert.equal(rows[9][1], `"'=Bo, ""B"""`);
  }));

test('SVG and PNG pictures decode and show the paths', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'three.json');
    const svg = await downloadOf(page, '#export-svg');
    // Decoded in a blank page of its own: the app's Content-Security-Policy loads no images from
    // blob: addresses, and a picture saved is opened elsewhere anyway.
    const viewer = await page.context().newPage();
    const found = await viewer.evaluate(async (text) => {
      const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
      const image = new Image();
      image.src = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
      await image.decode();
      const first = doc.querySelector('polyline.path').getAttribute('points').split(' ');
      const viewBox = doc.documentElement.getAttribute('viewBox').split(' ').map(Number);
      return {
        errors: doc.querySelectorAll('parsererror').length,
        paths: doc.querySelectorAll('polyline.path').length,
        starts: doc.querySelectorAll('circle.start').length,
        ends: doc.querySelectorAll('rect.end').length,
        first: first[0],
        last: first.at(-1),
        colour: doc.querySelector('polyline.path').getAttribute('stroke'),
        width: image.naturalWidth,
        viewBox,
      };
    }, svg.bytes.toString('utf8'));
    await viewer.close();
    // The stage's 600 units across the 3000 pixels less two margins of 120: 4.6 pixels a unit, the
    // stage's corner at (120, 196.8), under the title.
    const picture = ([x, y]) => `${Number((120 + 4.6 * x).toFixed(2))},${Number((196.8 + 4.6 * y).toFixed(2))}`;
    assert.deepEqual(found, { errors: 0, paths: 3, starts: 3, ends: 3, first: picture([100, 100]), last: picture([500, 100]), colour: '#dd3333', width: found.width, viewBox: found.viewBox });
    assert.ok(found.width > 0, 'the SVG decodes to a picture');
    assert.equal(found.viewBox[2], 3000);

    const png = await downloadOf(page, '#export-png');
    assert.equal(png.name, 'three.png');
    const pixels = await page.evaluate(async (base64) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const g = canvas.getContext('2d');
      g.drawImage(bitmap, 0, 0);
      // As the SVG lays it out: 4.6 pixels a unit from (120, 196.8).
      const at = ([x, y]) => Array.from(g.getImageData(Math.round(120 + 4.6 * x), Math.round(196.8 + 4.6 * y), 1, 1).data.slice(0, 3));
      return { width: bitmap.width, height: bitmap.height, ana: at([300, 100]), bo: at([300, 300]), empty: at([200, 250]) };
    }, png.bytes.toString('base64'));
    assert.equal(pixels.width, 3000);
    assert.equal(pixels.height, found.viewBox[3], 'the SVG’s size');
    assert.deepEqual(pixels.ana, [221, 51, 51], 'Ana’s path in her colour');
    assert.deepEqual(pixels.bo, [51, 51, 221], 'Bo’s path in his');
    assert.notDeepEqual(pixels.empty, [221, 51, 51]);
  }));

test('cue sheets: one printed page per dancer with the places at each formation', () =>
  runApp(session, {}, async ({ page }) => {
    await page.addInitScript(() => {
      window.print = () => {
        window.printed = (window.printed ?? 0) + 1;
      };
    });
    await page.reload();
    await page.waitForFunction(() => window.sambaApp?.ready).then(() => page.evaluate(() => window.sambaApp.ready));
    await openFile(page, PIECE, 'three.json');
    await page.click('#export-cues');
    assert.equal(await page.evaluate(() => window.printed), 1);
    const sheets = page.locator('#cue-sheets .cue-sheet');
    assert.equal(await sheets.count(), 3);
    assert.equal(await sheets.nth(1).locator('h2').textContent(), '=Bo, "B" (dancer 2)');
    const rows = await sheets.nth(0).locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [...tr.cells].map((cell) => cell.textContent)));
    assert.deepEqual(rows, [['Start', '1-1', '0.0', '4 m stage right', '6.00', 'upstage right'], ['End', '2-1', '4.0', '4 m stage left', '6.00', 'upstage left']]);
    assert.equal(await sheets.nth(0).locator('svg polyline.path').count(), 1, 'the path drawn small');
    assert.equal(await sheets.nth(0).locator('svg text.audience').textContent(), 'Audience', 'the audience’s side marked');
    await page.emulateMedia({ media: 'print' });
    assert.equal(await page.locator('#stage').isVisible(), false, 'only the sheets are printed');
    assert.equal(await sheets.nth(2).isVisible(), true);
    assert.equal(await sheets.nth(0).evaluate((sheet) => getComputedStyle(sheet).breakAfter), 'page');
  }));
