// SPDX-License-Identifier: MIT
// bench-web.mjs: how fast the page answers edits, in Debian's Chromium, by the page's own
// measurements (window.sambaApp.stats()): for every redrawn choreography, the time from the input
// event it answers to the end of its drawing, counted from the event's time stamp (input delivery
// included) and from the moment the page handled the event.
//
//   node build-scripts/bench-web.mjs            30 dancers (a line to a circle on the 800 x 500
//                                                stage): one end position dragged with the mouse,
//                                                a move asked for every 16 ms, 240 moves
//   MOVE_INTERVAL_MS=0 node build-scripts/bench-web.mjs   moves as fast as Playwright delivers them
//   node build-scripts/bench-web.mjs hundred    100 dancers: the same drag, then "Add dancer"
//                                                clicked 20 times (100 to 120 dancers)
// Needs build-scripts/build-wasm.sh first.
import { launchChromium } from './chromium.mjs';
import { startServer } from './serve.mjs';

const HUNDRED = process.argv[2] === 'hundred';
const DANCERS = HUNDRED ? 100 : 30;
const MOVES = 240;
const ADDS = 20;
const MOVE_INTERVAL_MS = Number(process.env.MOVE_INTERVAL_MS ?? 16);

const start = Array.from({ length: DANCERS }, (_, i) => [100 + (600 * i) / (DANCERS - 1), 420]);
const end = Array.from({ length: DANCERS }, (_, i) => {
  const angle = Math.PI + (2 * Math.PI * i) / DANCERS;
  return [400 + 170 * Math.cos(angle), 220 + 170 * Math.sin(angle)];
});

const round = (value) => Number(value.toFixed(2));
function summary(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const quantile = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
  return { median: round(quantile(0.5)), p90: round(quantile(0.9)), max: round(sorted.at(-1)) };
}

const { server, url } = await startServer({ port: 0 });
const browser = await launchChromium();
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 800 } });
  await page.goto(url);
  await page.evaluate(() => window.sambaApp.ready);
  await page.setInputFiles('#open-file', { name: 'bench.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ start, end })) });
  await page.waitForFunction((n) => window.sambaApp.state().start.length === n, DANCERS);
  await page.evaluate(() => window.sambaApp.settled());
  const settledResult = await page.evaluate(() => window.sambaApp.result());
  const stats = () => page.evaluate(() => window.sambaApp.stats());

  const before = await stats();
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
  const dragged_ = await stats();
  const fromEvent = dragged_.editToDrawSamples.slice(before.editToDrawSamples.length);
  const fromHandling = dragged_.handledToDrawSamples.slice(before.handledToDrawSamples.length);
  const report = {
    dancers: DANCERS,
    frames: 30,
    passesAtRest: settledResult.passes,
    moves: MOVES,
    movesPerSecond: Number((MOVES / dragSeconds).toFixed(1)),
    redraws: fromEvent.length,
    moveToDrawMs: summary(fromEvent),
    handledToDrawMs: summary(fromHandling),
    // The steadied (full) choreography of the drag's last position, once the drag stopped.
    lastMoveToSteadiedDrawMs: round(dragged_.handledToFullDrawSamples.at(-1)),
    drawMs: summary(dragged_.drawSamples),
    lastSolveMs: round(dragged_.solveMilliseconds),
  };

  if (HUNDRED) {
    // Each click's own answer: the drawing of the choreography with the added dancer. The clicks
    // are plain mouse input at the button (Playwright's element clicks first probe the page's
    // layout, which would be counted in).
    const clicks = { fromEvent: [], fromHandling: [], solveMs: [], fullFromHandling: [] };
    const button = await page.locator('#add-dancer').boundingBox();
    for (let k = 0; k < ADDS; ++k) {
      const seen = (await stats()).editToDrawSamples.length;
      await page.mouse.click(button.x + button.width / 2, button.y + button.height / 2);
      await page.evaluate(() => window.sambaApp.settled());
      if ((await page.evaluate(() => window.sambaApp.state().start.length)) !== DANCERS + k + 1) throw new Error('the click added no dancer');
      const after = await stats();
      // The samples of this click (one, unless a resize redrew an older answer too): its last.
      if (after.editToDrawSamples.length === seen) throw new Error('the added dancer was never drawn');
      clicks.fromEvent.push(after.editToDrawSamples.at(-1));
      clicks.fromHandling.push(after.handledToDrawSamples.at(-1));
      clicks.solveMs.push(after.solveMilliseconds);
      clicks.fullFromHandling.push(after.handledToFullDrawSamples.at(-1));
    }
    report.adds = ADDS;
    report.addToDrawMs = summary(clicks.fromEvent);
    report.addHandledToDrawMs = summary(clicks.fromHandling);
    report.addToSteadiedDrawMs = summary(clicks.fullFromHandling);
    report.addSolveMs = summary(clicks.solveMs);
  }
  console.log(JSON.stringify(report));
} finally {
  await browser.close();
  server.close();
}
