// painter.test.mjs: a large crowd's dancers between formations are painted in a worker
// (crowd-painter.js) with the picture the page draws itself, at several zooms; when the worker
// fails, the page draws them itself and says so.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp, settle, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// 2500 dancers (over crowd-painter.js's PAINTED_DANCERS) on a grid a metre apart that turns a little,
// holding hands in a chain and across the grid (long links), moving in straight lines so that it
// computes and checks at once.
function grid() {
  const [columns, rows] = [50, 50];
  const start = [];
  const end = [];
  for (let r = 0; r < rows; ++r)
    for (let c = 0; c < columns; ++c) {
      const [x, y] = [50 * c - 1225, 50 * r - 1225];
      start.push([1500 + x, 1500 + y]);
      end.push([1600 + 0.9 * (Math.cos(0.3) * x - Math.sin(0.3) * y), 1550 + 0.9 * (Math.sin(0.3) * x + Math.cos(0.3) * y)]);
    }
  const n = start.length;
  const links = [...Array.from({ length: n - 1 }, (_, i) => [i, i + 1]), ...Array.from({ length: 200 }, (_, k) => [k, n - 1 - 7 * k])];
  return { start, end, links, settings: { motion: 'linear' } };
}

// Reads the stage's pixels into the page's list `kept[view]` (painted in the background) or compares
// them with it (drawn by the page); returns the last drawing's figure ({time, painted}), the pixels
// of the figure's links (#6f6f6f), and the pixels differing by more than 2 in a channel from those
// kept.
const picture = (page, view, compare) =>
  page.evaluate(
    ([v, against]) => {
      const canvas = document.getElementById('stage');
      const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      window.kept ??= [];
      let [links, differing] = [0, 0];
      for (let k = 0; k < data.length; k += 4) {
        if (data[k] === 0x6f && data[k + 1] === 0x6f && data[k + 2] === 0x6f) ++links;
        if (against && [0, 1, 2, 3].some((j) => Math.abs(data[k + j] - window.kept[v][k + j]) > 2)) ++differing;
      }
      if (!against) window.kept[v] = data;
      return { figure: window.sambaApp.stats().drawings.at(-1).figure, links, differing, pixels: data.length / 4 };
    },
    [view, compare],
  );

// The views compared, each from the fitted one: as fitted, zoomed in twice, zoomed out, panned.
const VIEWS = [[], ['+', '+'], ['-', '-'], ['+', 'Control+ArrowLeft', 'Control+ArrowUp', 'Control+ArrowUp']];

async function pictures(page, compare) {
  const shown = [];
  for (const [v, keys] of VIEWS.entries()) {
    await page.keyboard.press('0');
    for (const key of keys) await page.keyboard.press(key);
    await settle(page);
    shown.push(await picture(page, v, compare));
  }
  return shown;
}

test('a large crowd painted in the background looks as the page draws it, at several zooms; a failed painter leaves the drawing to the page, with a message', { timeout: 120000 }, () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, grid(), 'grid.json');
    // Played a moment and paused: the dancers between formations.
    await page.locator('#stage').focus();
    await page.keyboard.press('Space');
    await page.waitForTimeout(600);
    await page.keyboard.press('Space');
    await settle(page);
    const time = (await page.evaluate(() => window.sambaApp.selection())).time;
    assert.ok(time > 0 && time < 1, `paused at ${time}`);

    const painted = await pictures(page, false);
    for (const { figure } of painted) assert.deepEqual(figure, { time, painted: true });
    // The fitted view shows the links (not an empty picture).
    assert.ok(painted[0].links > 500, `${painted[0].links} pixels of links`);

    await page.evaluate(() => window.sambaApp.forceCrowdPainterFault());
    await page.waitForFunction(() => document.getElementById('status').textContent.includes("drawn on the page's own thread"));
    assert.match(await statusText(page), /its drawing worker stopped with an error/);
    const drawnHere = await pictures(page, true);
    drawnHere.forEach(({ figure, differing, pixels }, v) => {
      assert.deepEqual(figure, { time, painted: false });
      assert.ok(differing <= pixels / 1000, `view ${v}: ${differing} pixels differ`);
    });
  }));
