// SPDX-License-Identifier: MIT
// pictures.test.mjs: the PNG and SVG pictures of a 48-marcher piece, decoded: every start, end,
// key-formation and pin mark, every name, number or initials, the grid and the audience's side,
// a legend, nothing cut off (a marcher off the field is in the picture), the SVG plain text a
// vector editor opens; the PNG's pixels where the SVG puts each mark.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// 48 marchers on a football field (2.5 file units a foot), a block of 6 x 8 to a line, with a key
// formation halfway and a pin; marcher 48 ends 30 ft past the far sideline (off the field).
const NAMES = Array.from({ length: 48 }, (_, i) => `Marcher ${String.fromCharCode(65 + (i % 26))}${i >= 26 ? 'b' : ''} ${i + 1}`);
const block = Array.from({ length: 48 }, (_, i) => [300 + 25 * (i % 8), 150 + 25 * Math.floor(i / 8)]);
const line = Array.from({ length: 48 }, (_, i) => [100 + 14 * i, 300]);
line[47] = [800, -75];
const PIECE = {
  title: 'Band drill: the opener',
  start: block,
  end: line,
  dancers: NAMES.map((name) => ({ name, color: '' })),
  formations: [{ t: 0.5, at: block.map(([x, y]) => [x - 100, y + 60]) }],
  pins: [{ dancer: 3, t: 0.25, at: [200, 120] }],
  settings: { motion: 'linear' },
  stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, corner: [0, 0], hashes: 'college' },
};

async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

test('the SVG and PNG pictures of 48 marchers hold every mark and name, the field, a legend, nothing cut off', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'drill.json');
    const svg = await downloadOf(page, '#export-svg');
    assert.equal(svg.name, 'band-drill-the-opener.svg');
    const text = svg.bytes.toString('utf8');
    assert.match(text, /^<\?xml version="1.0" encoding="UTF-8"\?>\n<svg /, 'an XML file a vector editor opens');
    assert.doesNotMatch(text, /<style|<script|class="[^"]*"[^>]*style=/, 'no style sheet or script: every style an attribute');
    // Read in a blank page (the app's Content-Security-Policy loads no blob: images).
    const viewer = await page.context().newPage();
    const svgFound = await viewer.evaluate(async (source) => {
      const doc = new DOMParser().parseFromString(source, 'image/svg+xml');
      const texts = (selector) => [...doc.querySelectorAll(selector)].map((element) => element.textContent);
      const image = new Image();
      image.src = URL.createObjectURL(new Blob([source], { type: 'image/svg+xml' }));
      await image.decode();
      const viewBox = doc.documentElement.getAttribute('viewBox').split(' ').map(Number);
      const starts = [...doc.querySelectorAll('circle.start')].map((circle) => ['cx', 'cy', 'r'].map((key) => Number(circle.getAttribute(key))));
      const ends = [...doc.querySelectorAll('rect.end')].map((rect) => ['x', 'y', 'width'].map((key) => Number(rect.getAttribute(key))));
      // Laid out in the page, so that each shape's box can be measured.
      const shown = document.body.appendChild(document.importNode(doc.documentElement, true));
      const extents = [...shown.querySelectorAll('circle, rect.end, polygon, polyline, text')].flatMap((element) => {
        const box = element.getBBox();
        return [box.x, box.y, box.x + box.width, box.y + box.height];
      });
      return {
        errors: doc.querySelectorAll('parsererror').length,
        viewBox,
        title: doc.querySelector('text.title')?.textContent,
        starts,
        ends,
        keys: doc.querySelectorAll('polygon.key').length,
        pins: doc.querySelectorAll('polygon.pin').length,
        paths: doc.querySelectorAll('polyline.path').length,
        labels: texts('text.label'),
        names: texts('text.name'),
        legend: texts('text.legend-name'),
        grid: doc.querySelectorAll('path.grid, path.yard-lines').length,
        hashes: doc.querySelectorAll('path.hashes').length,
        audience: texts('text.audience'),
        decoded: image.naturalWidth > 0,
        extents,
      };
    }, text);
    await viewer.close();
    assert.equal(svgFound.errors, 0);
    assert.ok(svgFound.decoded, 'the SVG decodes to a picture');
    assert.equal(svgFound.title, 'Band drill: the opener');
    assert.equal(svgFound.starts.length, 48);
    assert.equal(svgFound.ends.length, 48);
    assert.equal(svgFound.keys, 48);
    assert.equal(svgFound.pins, 1);
    assert.equal(svgFound.paths, 48);
    // Every mark carries its marcher's initials (numbers where initials repeat: "MA" for marchers
    // 1 and 27 both): 48 starts, 48 key formation places and 48 ends, each a label.
    assert.equal(svgFound.labels.length, 3 * 48);
    assert.deepEqual(svgFound.labels.slice(0, 3), ['1', '2', '3']);
    // Every name in the legend, in order; names beside the marks where they fit.
    assert.deepEqual(svgFound.legend, NAMES);
    assert.ok(svgFound.names.length > 0 && svgFound.names.every((name) => NAMES.includes(name)));
    assert.ok(svgFound.grid >= 1 && svgFound.hashes === 1, 'the field: its yard lines and hashes');
    assert.deepEqual(svgFound.audience, ['Audience']);
    // Nothing cut off: every shape inside the picture, the marcher off the field too.
    const [, , width, height] = svgFound.viewBox;
    for (let k = 0; k < svgFound.extents.length; k += 4) {
      const [x0, y0, x1, y1] = svgFound.extents.slice(k, k + 4);
      assert.ok(x0 >= 0 && y0 >= 0 && x1 <= width && y1 <= height, `a shape at ${x0}, ${y0} to ${x1}, ${y1} inside ${width} x ${height}`);
    }

    // The PNG, decoded: the same layout, each marcher's colour on its start ring and end square.
    const png = await downloadOf(page, '#export-png');
    assert.equal(png.name, 'band-drill-the-opener.png');
    const colours = await page.evaluate(async () => {
      const { dancerColor } = await import('./piece/dancers.js');
      const piece = window.sambaApp.state();
      return piece.start.map((_, i) => dancerColor(piece, i).match(/[0-9a-f]{2}/giu).map((hex) => parseInt(hex, 16)));
    });
    const pngFound = await page.evaluate(
      async ({ base64, starts, ends }) => {
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const g = canvas.getContext('2d');
        g.drawImage(bitmap, 0, 0);
        const at = (x, y) => Array.from(g.getImageData(Math.round(x), Math.round(y), 1, 1).data.slice(0, 3));
        return {
          width: bitmap.width,
          height: bitmap.height,
          // The ring of a start mark, left of its centre (its label is in the middle); the fill of
          // an end square, near its lower left corner.
          rings: starts.map(([cx, cy, r]) => at(cx - r, cy)),
          fills: ends.map(([x, y, size]) => at(x + size * 0.15, y + size * 0.85)),
        };
      },
      { base64: png.bytes.toString('base64'), starts: svgFound.starts, ends: svgFound.ends },
    );
    assert.equal(pngFound.width, width);
    assert.equal(pngFound.height, height);
    const near = (a, b) => a.every((c, k) => Math.abs(c - b[k]) <= 40);
    pngFound.rings.forEach((rgb, i) => assert.ok(near(rgb, colours[i]), `marcher ${i + 1}’s start ring: ${rgb} for ${colours[i]}`));
    // An end square may lie under a later marcher's label or mark where the line is dense; most show.
    const shown = pngFound.fills.filter((rgb, i) => near(rgb, colours[i])).length;
    assert.ok(shown >= 44, `${shown} end squares of 48 in their colours`);
  }));
