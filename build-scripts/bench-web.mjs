// bench-web.mjs: how fast the page answers a drag. Opens SAMBA Studio in Debian's Chromium, loads
// 30 dancers (a line to a circle on the 800 x 500 stage), drags one dancer's end position with the
// mouse, asking for a move every 16 ms (Playwright delivers 15 to 21 a second), and reports the
// page's own measurements (window.sambaApp.stats()): for every redrawn choreography, the time from
// the pointer move it answers to the end of its drawing, and the solver's time.
//
//   node build-scripts/bench-web.mjs        (needs build-scripts/build-wasm.sh first)
//   MOVE_INTERVAL_MS=0 node build-scripts/bench-web.mjs   moves as fast as Playwright delivers them
import { chromium } from 'playwright-core';

import { startServer } from './serve.mjs';

const DANCERS = 30;
const MOVES = 240;
const MOVE_INTERVAL_MS = Number(process.env.MOVE_INTERVAL_MS ?? 16);

const start = Array.from({ length: DANCERS }, (_, i) => [100 + (600 * i) / (DANCERS - 1), 420]);
const end = Array.from({ length: DANCERS }, (_, i) => {
  const angle = Math.PI + (2 * Math.PI * i) / DANCERS;
  return [400 + 170 * Math.cos(angle), 220 + 170 * Math.sin(angle)];
});

const { server, url } = await startServer({ port: 0 });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 800 } });
  await page.goto(url);
  await page.evaluate(() => window.sambaApp.ready);
  await page.setInputFiles('#open-file', { name: 'bench.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ start, end })) });
  await page.waitForFunction(() => window.sambaApp.state().start.length === 30);
  await page.evaluate(() => window.sambaApp.settled());
  const settledResult = await page.evaluate(() => window.sambaApp.result());

  const samplesBefore = (await page.evaluate(() => window.sambaApp.stats())).editToDrawSamples.length;
  const dragged = end[7];
  const [x0, y0] = await page.evaluate((p) => window.sambaApp.toScreen(p), dragged);
  const [x1, y1] = await page.evaluate((p) => window.sambaApp.toScreen(p), [dragged[0] + 120, dragged[1] + 90]);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  const began = Date.now();
  for (let m = 1; m <= MOVES; ++m) {
    // Back and forth, so the formation keeps changing.
    const phase = Math.sin((Math.PI * 4 * m) / MOVES);
    await page.mouse.move(x0 + (x1 - x0) * Math.abs(phase), y0 + (y1 - y0) * phase);
    if (MOVE_INTERVAL_MS > 0) await page.waitForTimeout(MOVE_INTERVAL_MS);
  }
  const dragSeconds = (Date.now() - began) / 1000;
  await page.mouse.up();
  await page.evaluate(() => window.sambaApp.settled());
  const stats = await page.evaluate(() => window.sambaApp.stats());
  const samples = stats.editToDrawSamples.slice(samplesBefore).sort((a, b) => a - b);
  const quantile = (q) => samples[Math.min(samples.length - 1, Math.floor(q * samples.length))];
  console.log(
    JSON.stringify({
      dancers: DANCERS,
      frames: 30,
      passesAtRest: settledResult.passes,
      moves: MOVES,
      movesPerSecond: Number((MOVES / dragSeconds).toFixed(1)),
      redraws: samples.length,
      moveToDrawMs: { median: Number(quantile(0.5).toFixed(2)), p90: Number(quantile(0.9).toFixed(2)), max: Number(samples.at(-1).toFixed(2)) },
      lastSolveMs: Number(stats.solveMilliseconds.toFixed(2)),
    }),
  );
} finally {
  await browser.close();
  server.close();
}
