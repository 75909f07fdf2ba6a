// SPDX-License-Identifier: MIT
// crowds.mjs: what the crowd tests share: a 5000-dancer piece, opened as a person opens a file, and
// the playback of a piece and a drag in the 1000-drone example.
import { loadExample, settle, state, toScreen } from './harness.mjs';

// 5000 dancers in a 100 x 50 block over the stage that shrinks and turns; SAMBA's first pass only
// (motion lisama) so the piece is computed in seconds, and its paths are as curved as SAMBA's.
export function block5000() {
  const start = [];
  const end = [];
  for (let r = 0; r < 50; ++r)
    for (let c = 0; c < 100; ++c) {
      const [x, y] = [40 + 7.2 * c, 40 + 8.4 * r];
      start.push([x, y]);
      const [dx, dy] = [x - 400, y - 250];
      end.push([400 + 0.6 * (Math.cos(0.8) * dx - Math.sin(0.8) * dy), 250 + 0.6 * (Math.sin(0.8) * dx + Math.cos(0.8) * dy)]);
    }
  return { start, end, links: [], settings: { motion: 'lisama', radius: 25 } };
}

// Opens the 5000-dancer piece with the Open button's file input; computing it takes a while.
export async function openBlock5000(page) {
  await page.setInputFiles('#open-file', { name: 'block-5000.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(block5000())) });
  await page.waitForFunction(() => document.getElementById('status').textContent.includes('block-5000.json'), null, { timeout: 150000 });
  await settle(page);
}

// Plays the piece from the keyboard (the Play button focused, Enter) and counts the animation frames
// in which the time shown moved (each a drawing of the dancers in motion), from the fourth for two
// seconds or until the piece ends. Returns {drawings, seconds, times}.
export async function measurePlayback(page) {
  await page.locator('#play').focus();
  await page.keyboard.press('Enter');
  return page.evaluate(
    () =>
      new Promise((resolve) => {
        let last = window.sambaApp.selection().time;
        let [drawings, warmup, began] = [0, 3, null];
        const times = [];
        const step = (now) => {
          const { time, playing } = window.sambaApp.selection();
          if (time !== last) {
            if (warmup > 0) --warmup;
            else if (began === null) began = now;
            else ++drawings, times.push(time);
          }
          last = time;
          if (!playing || (began !== null && now - began >= 2000)) resolve({ drawings, seconds: began === null ? 0 : (now - began) / 1000, times });
          else requestAnimationFrame(step);
        };
        requestAnimationFrame(step);
      }),
  );
}

// Opens the 1000-drone example, edits its end, drags the drone at the heart's left lobe outward in
// 20 mouse moves and waits for the steadied result. Returns {piece, dancer, moved, longTasks}: the
// durations (ms) of the main thread's long tasks (PerformanceObserver 'longtask') from the press on.
export async function dragDrone(page) {
  await loadExample(page, 'drone-show');
  const piece = await state(page);
  await page.getByRole('button', { name: 'End', exact: true }).click();
  await page.evaluate(() => {
    window.longTasks = [];
    new PerformanceObserver((list) => window.longTasks.push(...list.getEntries().map((entry) => entry.duration))).observe({ type: 'longtask' });
  });
  const dancer = piece.end.reduce((best, p, i) => (p[0] < piece.end[best][0] ? i : best), 0);
  const [x, y] = await toScreen(page, piece.end[dancer]);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let step = 1; step <= 20; ++step) {
    await page.mouse.move(x - 2 * step, y - step);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await settle(page);
  // Where the pointer let go, in file units.
  const { scale } = await page.evaluate(() => window.sambaApp.view());
  const target = [piece.end[dancer][0] - 40 / scale, piece.end[dancer][1] - 20 / scale];
  return { piece, dancer, target, scale, moved: (await state(page)).end[dancer], longTasks: await page.evaluate(() => window.longTasks) };
}
