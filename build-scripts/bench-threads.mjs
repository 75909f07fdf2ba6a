// SPDX-License-Identifier: MIT
// bench-threads.mjs: the crowd cases of `samba-choreo bench crowds` (src/samples/samples.h) solved by
// the app's own worker for whole computations (web/solver/worker.js, named as samba.js's
// THREADED_WORKER_NAME) in Debian's Chromium, headless: on a cross-origin isolated page, where the
// passes share the cores (the module with threads, up to 4), and on a plain one (the module
// without), side by side, each case on both pages in turn. Checks that both give the same bits.
// Each page's worker first solves the smallest case twice, so that both run optimised code, as the
// app's long-lived worker does.
//
//   node build-scripts/bench-threads.mjs [MOST_DANCERS] [RUNS]   (default 1000 and 1; needs build-wasm.sh)
//
// Prints one JSON line per case (the median of RUNS solves on each page, the worker's own timing of
// the solve), then a Markdown table with the log-log slope of the time per pass from the smallest size.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { THREADED_WORKER_NAME, createSolver } from '../web/solver/samba.js';
import { launch } from '../tests/web/harness.mjs';
import { loadBenchCases } from './bench-cases.mjs';

const root = fileURLToPath(new URL('../', import.meta.url));
const mostDancers = Number(process.argv[2] ?? 1000);
const runs = Number(process.argv[3] ?? 1);
const reader = await createSolver({ wasmBinary: readFileSync(`${root}web/wasm/samba-core.wasm`) });
const cases = (await loadBenchCases())
  .crowdCases()
  .map(({ name, json }) => ({ name, choreography: reader.validate(json).choreography }))
  .filter(({ choreography }) => choreography.start.length <= mostDancers);

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

// A page of the app's origin with a solver worker of its own; solve(choreography) resolves to the
// worker's answer: {ok, frames, passes, threads, milliseconds, ...}.
async function solverPage(session) {
  const page = await session.browser.newPage();
  await page.goto(`${session.url}index.html`);
  await page.evaluate((name) => {
    const worker = new Worker('./worker.js', { type: 'module', name });
    let next = 0;
    window.benchSolve = (choreography) =>
      new Promise((resolve) => {
        const id = ++next;
        worker.addEventListener('message', function answer({ data }) {
          if (data.id !== id || data.progress) return;
          worker.removeEventListener('message', answer);
          resolve({ ...data, frames: Array.from(data.frames ?? []) });
        });
        worker.postMessage({ id, choreography });
      });
  }, THREADED_WORKER_NAME);
  const solve = async (choreography) => {
    const answer = await page.evaluate((c) => window.benchSolve(c), choreography);
    if (!answer.ok) throw new Error(answer.message);
    return answer;
  };
  // The worker's first solve is on the module without threads, its later ones on the module with
  // (worker.js): two warm-ups.
  await solve(cases[0].choreography);
  await solve(cases[0].choreography);
  return { solve, isolated: await page.evaluate(() => crossOriginIsolated) };
}

const [isolatedSession, plainSession] = await Promise.all([launch(), launch({ isolated: false })]);
const lines = [];
try {
  const shared = await solverPage(isolatedSession);
  const alone = await solverPage(plainSession);
  if (!shared.isolated || alone.isolated) throw new Error('the pages are not isolated and plain as asked');
  for (const { name, choreography } of cases) {
    const sharedMs = [];
    const aloneMs = [];
    let sharedAnswer;
    let aloneAnswer;
    for (let run = 0; run < runs; ++run) {
      sharedAnswer = await shared.solve(choreography);
      aloneAnswer = await alone.solve(choreography);
      sharedMs.push(sharedAnswer.milliseconds);
      aloneMs.push(aloneAnswer.milliseconds);
    }
    const sameBits = sharedAnswer.frames.length === aloneAnswer.frames.length && sharedAnswer.frames.every((v, k) => Object.is(v, aloneAnswer.frames[k]));
    if (!sameBits) throw new Error(`${name} of ${choreography.start.length}: the pages' choreographies differ`);
    const line = {
      case: name,
      dancers: choreography.start.length,
      passes: sharedAnswer.passes,
      threads: sharedAnswer.threads,
      oneThreadMs: Number(median(aloneMs).toFixed(1)),
      threadsMs: Number(median(sharedMs).toFixed(1)),
      speedUp: Number((median(aloneMs) / median(sharedMs)).toFixed(2)),
      sameBits,
    };
    lines.push(line);
    console.log(JSON.stringify(line));
  }
} finally {
  await Promise.all([isolatedSession.close(), plainSession.close()]);
}

console.log('\n| case | dancers | passes | threads | one thread ms | threads ms | speed-up | slope per pass (one, threads) |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const line of lines) {
  const first = lines.find(({ case: name }) => name === line.case);
  const slope = (ms, firstMs) => Math.log(ms / line.passes / (firstMs / first.passes)) / Math.log(line.dancers / first.dancers);
  const slopes = line === first ? '' : `${slope(line.oneThreadMs, first.oneThreadMs).toFixed(2)}, ${slope(line.threadsMs, first.threadsMs).toFixed(2)}`;
  console.log(`| ${line.case} | ${line.dancers} | ${line.passes} | ${line.threads} | ${line.oneThreadMs} | ${line.threadsMs} | ${line.speedUp} | ${slopes} |`);
}
