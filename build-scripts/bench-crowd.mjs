// SPDX-License-Identifier: MIT
// bench-crowd.mjs: the app with a crowd, in Debian's Chromium (headless, software rendering), on a
// cross-origin isolated page (build-scripts/serve.mjs). For random crowds of 1,000, 5,000 and 10,000
// dancers (`samba-choreo bench crowd random N 1 --write`, opened with the Open button's file input):
//   placesMs     from the file chosen (its change event) to the first drawing of the crowd's places
//   steadiedMs   from the file chosen to the first drawing of its steadied paths; progressMs: to
//                the progress line and its Cancel button shown meanwhile (null: never shown)
//   solveMs      the solve in the page's solver worker (the core's reading of the text included)
//   nativeMs     the native tool's solve of the same crowd on two threads (`bench crowd random N 1 2`)
//   openLongestMs  the page's longest task from the file chosen until the page is settled and idle
//   playDrawingsPerSecond, playLongestMs  playback from the keyboard (Space): the drawings a second
//                that show the dancers at a new time, over two seconds from the fourth, and the
//                longest task meanwhile
//   dragLongestMs  a dancer of the end formation dragged with the mouse (20 moves), from the press
//                to the drawn steadied result
//   heapMB       the page's JavaScript memory after opening, its workers included
//                (performance.measureUserAgentSpecificMemory); solverMB the solver's module memory
// Each size RUNS times (default 3) in fresh browser contexts, printed run by run as JSON lines, then
// a Markdown table of the medians and how many runs had a task over 50 ms while opening, playing
// and dragging (a task that long comes in a few runs of many, which one run or the medians miss:
// compare 16 runs or more). Long tasks: PerformanceObserver 'longtask' (over 50 ms).
//
//   node build-scripts/bench-crowd.mjs [SIZES...]     (default 1000 5000 10000; RUNS=5 for five runs)
// Needs the native build (build/native/samba-choreo) and build-scripts/build-wasm.sh first.
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

import { launch, openApp, settle } from '../tests/web/harness.mjs';

const root = fileURLToPath(new URL('../', import.meta.url));
const tool = `${root}build/native/samba-choreo`;
const sizes = process.argv.length > 2 ? process.argv.slice(2).map(Number) : [1000, 5000, 10000];
const RUNS = Number(process.env.RUNS ?? 3);
const SEED = 1;
// The browser's own flag: measureUserAgentSpecificMemory answers at once instead of at the next
// collection of the garbage (up to 20 s later).
const MEMORY_FLAG = '--enable-blink-features=ForceEagerMeasureMemory';

const median = (values) => {
  const sorted = values.filter((value) => value !== null).sort((a, b) => a - b);
  if (sorted.length === 0) return null;
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};
const round = (value, digits = 0) => (value === null ? null : Number(value.toFixed(digits)));

// Starts recording the page's long tasks (window.benchLongTasks: [{start, duration}]).
const recordLongTasks = (page) =>
  page.evaluate(() => {
    window.benchLongTasks = [];
    new PerformanceObserver((list) => window.benchLongTasks.push(...list.getEntries().map(({ startTime, duration }) => ({ start: startTime, duration })))).observe({ type: 'longtask' });
  });
const longestSince = (page, since) => page.evaluate((from) => Math.max(0, ...window.benchLongTasks.filter(({ start }) => start >= from).map(({ duration }) => duration)), since);
const now = (page) => page.evaluate(() => performance.now());

// Waits until the page has had no long task and no drawing for `quietMs` (the idle work after an
// edit: the table of places, the address), at most `mostMs`.
const quiet = (page, quietMs = 1000, mostMs = 20000) =>
  page.evaluate(
    ([quietFor, most]) =>
      new Promise((resolve) => {
        const began = performance.now();
        const step = () => {
          const lastTask = Math.max(0, ...window.benchLongTasks.map(({ start, duration }) => start + duration));
          const lastDrawing = window.sambaApp.stats().drawings.at(-1)?.at ?? 0;
          const t = performance.now();
          if (t - Math.max(lastTask, lastDrawing, began) >= quietFor || t - began >= most) resolve();
          else setTimeout(step, 100);
        };
        step();
      }),
    [quietMs, mostMs],
  );

async function openCrowd(page, n, text) {
  await page.evaluate(() => {
    window.benchChosenAt = null;
    window.benchProgressAt = null;
    document.getElementById('open-file').addEventListener('change', () => (window.benchChosenAt = performance.now()), { capture: true, once: true });
    const progress = document.getElementById('progress');
    new MutationObserver(() => {
      if (!progress.hidden && window.benchChosenAt !== null) window.benchProgressAt ??= performance.now();
    }).observe(progress, { attributes: true, attributeFilter: ['hidden'] });
  });
  await page.setInputFiles('#open-file', { name: `random-${n}.json`, mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction((name) => document.getElementById('status').textContent.includes(name), `random-${n}.json`, { timeout: 300000 });
  await settle(page);
  return page.evaluate((dancers) => {
    const chosen = window.benchChosenAt;
    const drawings = window.sambaApp.stats().drawings.filter(({ at, dancers: count }) => at >= chosen && count === dancers);
    const places = drawings[0]?.at ?? null;
    const steadied = drawings.find(({ paths }) => paths === 'steadied')?.at ?? null;
    const { solveMilliseconds } = window.sambaApp.stats();
    const progress = window.benchProgressAt;
    return { chosen, placesMs: places === null ? null : places - chosen, steadiedMs: steadied === null ? null : steadied - chosen, progressMs: progress === null ? null : progress - chosen, solveMs: solveMilliseconds };
  }, n);
}

// Plays the piece from its start (Space on the stage) and counts the drawings that showed a new
// time over two seconds from its fourth drawing.
async function play(page) {
  await page.locator('#stage').focus();
  const began = await now(page);
  await page.keyboard.press('Space');
  await page.waitForFunction((since) => !window.sambaApp.selection().playing || window.sambaApp.stats().drawings.filter(({ at }) => at >= since).length > 3, began);
  const from = await now(page);
  await page.waitForTimeout(2000);
  const counted = await page.evaluate((since) => {
    const drawings = window.sambaApp.stats().drawings.filter(({ at }) => at >= since);
    const moved = drawings.filter(({ time }, k) => k > 0 && time !== drawings[k - 1].time);
    return { moved: moved.length, seconds: drawings.length > 1 ? (drawings.at(-1).at - drawings[0].at) / 1000 : 0 };
  }, from);
  const longest = await longestSince(page, began);
  await page.keyboard.press('Space');
  await settle(page);
  return { perSecond: counted.seconds > 0 ? counted.moved / counted.seconds : null, longest };
}

// Drags the end place of the dancer farthest left outward in 20 mouse moves, 30 ms apart.
async function drag(page) {
  await page.getByRole('button', { name: 'End', exact: true }).click();
  await settle(page);
  const [x, y] = await page.evaluate(() => {
    const { end } = window.sambaApp.state();
    const dancer = end.reduce((best, p, i) => (p[0] < end[best][0] ? i : best), 0);
    return window.sambaApp.toScreen(end[dancer]);
  });
  const began = await now(page);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let step = 1; step <= 20; ++step) {
    await page.mouse.move(x - 2 * step, y - step);
    await page.waitForTimeout(30);
  }
  await page.mouse.up();
  await settle(page);
  return { longest: await longestSince(page, began) };
}

async function memory(page) {
  return page.evaluate(async () => {
    const measured = performance.measureUserAgentSpecificMemory ? await performance.measureUserAgentSpecificMemory() : null;
    return { heapBytes: measured?.bytes ?? null, solverBytes: window.sambaApp.solverMemory().bytes };
  });
}

const session = await launch({ args: [MEMORY_FLAG] });
const rows = [];
try {
  for (const n of sizes) {
    const text = execFileSync(tool, ['bench', 'crowd', 'random', String(n), String(SEED), '--write'], { encoding: 'utf8', maxBuffer: 64 << 20 });
    const native = JSON.parse(execFileSync(tool, ['bench', 'crowd', 'random', String(n), String(SEED), '2'], { encoding: 'utf8' }));
    const runs = [];
    for (let run = 1; run <= RUNS; ++run) {
      const { page, context } = await openApp(session);
      try {
        await recordLongTasks(page);
        const opened = await openCrowd(page, n, text);
        await quiet(page);
        const openLongest = await longestSince(page, opened.chosen);
        const { heapBytes, solverBytes } = await memory(page);
        const played = await play(page);
        const dragged = await drag(page);
        const line = {
          dancers: n,
          run,
          placesMs: round(opened.placesMs),
          steadiedMs: round(opened.steadiedMs),
          progressMs: round(opened.progressMs),
          solveMs: round(opened.solveMs),
          nativeMs: round(native.msThreads2),
          openLongestMs: round(openLongest),
          playDrawingsPerSecond: round(played.perSecond, 1),
          playLongestMs: round(played.longest),
          dragLongestMs: round(dragged.longest),
          heapMB: heapBytes === null ? null : round(heapBytes / 2 ** 20, 1),
          solverMB: solverBytes === null ? null : round(solverBytes / 2 ** 20, 1),
        };
        console.log(JSON.stringify(line));
        runs.push(line);
      } finally {
        await context.close();
      }
    }
    const row = { dancers: n };
    for (const key of Object.keys(runs[0]).filter((key) => !['dancers', 'run'].includes(key))) row[key] = median(runs.map((line) => line[key]));
    // A task over 50 ms in one run of eight leaves every median at 0: how many runs had one.
    for (const key of ['openLongestMs', 'playLongestMs', 'dragLongestMs']) row[`${key}Runs`] = runs.filter((line) => line[key] > 0).length;
    rows.push(row);
  }
} finally {
  await session.close();
}
console.log(`\nMedians of ${RUNS} runs:\n`);
console.log('| dancers | places ms | steadied ms | solve in the page ms | native solve ms | longest task opening ms | playback drawings/s | longest task playing ms | longest task dragging ms | page memory MB | solver memory MB |');
console.log('| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows)
  console.log(`| ${r.dancers} | ${r.placesMs} | ${r.steadiedMs} | ${r.solveMs} | ${r.nativeMs} | ${r.openLongestMs} | ${r.playDrawingsPerSecond} | ${r.playLongestMs} | ${r.dragLongestMs} | ${r.heapMB} | ${r.solverMB} |`);
console.log(`\nRuns of ${RUNS} with a task over 50 ms (opening / playing / dragging):`);
for (const r of rows) console.log(`- ${r.dancers} dancers: ${r.openLongestMsRuns} / ${r.playLongestMsRuns} / ${r.dragLongestMsRuns}`);
