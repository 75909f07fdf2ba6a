// SPDX-License-Identifier: MIT
// worker.js: the solver in a Web Worker, so a long computation never blocks drawing or input.
// Receives {id, text} (the choreography's JSON text). While solving, posts {id, progress: {pass,
// error}} at most every PROGRESS_MS (SAMBA's passes, error after each); answers {id, ok: true, n,
// frames, times?, passes, error, history, milliseconds, threads, memoryBytes} (frames, times and
// history as transferred Float64Arrays) or {id, ok: false, message, restart?}. restart: the module
// is not fit for another solve (its memory ran out and stays grown, or it trapped): the page
// terminates this worker and starts a fresh one (solver-client.js). threads: how many shared the
// passes (more than one only for a large dance where the page is cross-origin isolated, see
// solverReady below). memoryBytes: the module's memory after the solve; liveHandles: the JS values
// the module holds (Embind's handles), which must not grow from solve to solve
// (tests/web/leaks.test.mjs).
//
// Also receives {id, validate: text} (the text of a link or a file): answers {id, ok: true, json,
// missing, cost} (samba.js's validateText: the choreography as the core's normalized text, the
// fields of stage, timing and limits the text did not give, what solving it takes) or {id, ok:
// false, message}; reading 10,000 dancers takes most of a second, which the page's own thread must
// not spend. The page parses the text itself: a choreography sent as an object took the page's
// thread longer to receive. And {id, check: {choreography, frames, times, most}}: answers {id, ok:
// true, checks, totals} (see check below) or {id, ok: false, message}; checking a crowd takes as
// long. And {id, assign: {choreography, kept}}: answers {id, ok: true, choreography, travelBefore,
// travelAfter} (samba.js's assign) or {id, ok: false, message}.
//
// And {reserve: bytes}, no answer: the module that solves maps that much memory for a computation
// to come (samba.js's reserve), while the page reads a large piece.
//
// For the browser tests a request may carry `fault`, which makes this worker fail as a real one
// can: 'throw' (an error escapes the worker), 'hang' (it never answers), 'memory' (the module's
// memory is taken until it can grow no more, then the solve runs in what is left).
import { OutOfMemoryError, SambaError, THREADED_WORKER_NAME, canShareCores, createSolver } from './samba.js';

const PROGRESS_MS = 100;

// Every request but a solve, and this worker's first solve, go to the module without threads: it
// is ready soonest, so that the page's first drawing never waits for a pool of threads to start
// (docs/history.md, "On the cores of a cross-origin isolated page"). The worker named
// THREADED_WORKER_NAME starts the module with threads, where the page allows it, once its first
// answer is sent, and solves with it from then on: the same bits, a large piece on every core.
const solverReady = createSolver();
let everyCore = null;

const solverForSolving = () => everyCore ?? solverReady;

function startEveryCore() {
  if (everyCore !== null || self.name !== THREADED_WORKER_NAME || !canShareCores()) return;
  everyCore = createSolver({ threads: true }).catch(() => solverReady);
}

const FAULTS = {
  throw() {
    throw new Error('a failure forced by a test');
  },
  hang() {
    for (;;);
  },
};

async function takeAllMemory() {
  const { module } = await solverForSolving();
  for (let size = 64 * 1024 * 1024; size >= 8; size /= 2) while (module._malloc(size) !== 0);
}

async function solve(id, text) {
  try {
    const solver = await solverForSolving();
    const began = performance.now();
    let told = began;
    const result = solver.solveFlatText(text, (pass, error) => {
      const now = performance.now();
      if (now - told < PROGRESS_MS) return;
      told = now;
      self.postMessage({ id, progress: { pass, error } });
    });
    const milliseconds = performance.now() - began;
    const transfer = [result.frames.buffer, result.history.buffer];
    if (result.times) transfer.push(result.times.buffer);
    const liveHandles = solver.module.count_emval_handles();
    self.postMessage({ id, ok: true, ...result, milliseconds, memoryBytes: solver.memoryBytes, liveHandles }, transfer);
  } catch (error) {
    const known = error instanceof SambaError;
    const message = known ? error.message : `the solver failed: ${error?.message ?? error}`;
    self.postMessage({ id, ok: false, message, restart: !known || error instanceof OutOfMemoryError });
  }
  startEveryCore();
}

async function validate(id, text) {
  try {
    const solver = await solverReady;
    const { json, cost } = solver.validateText(text);
    // The core's reader fills in a stage, timing and limits for a file without them; a piece opens
    // without what its file did not have, as it was written (the core fills them in again each time).
    const given = JSON.parse(text);
    const missing = ['stage', 'timing', 'limits'].filter((field) => !(field in given));
    self.postMessage({ id, ok: true, json, missing, cost });
  } catch (error) {
    self.postMessage({ id, ok: false, message: error instanceof SambaError ? error.message : `the reader failed: ${error?.message ?? error}` });
  }
}

// The spacing, speed and acceleration checks and the separation proof of a result (samba.js's
// check), their lists cut to their first `most` entries each: a crowd packed tighter than the limit
// has a warning for nearly every pair, which the page lists only the first of. totals: how many of
// each there are.
async function check(id, { choreography, frames, times, most }) {
  try {
    const solver = await solverReady;
    const checks = solver.check(choreography, { frames, times });
    const lists = ['spacing', 'speed', 'acceleration', 'offStage'];
    const totals = Object.fromEntries(lists.map((list) => [list, checks[list].length]));
    totals.forbidding = checks.proof.forbidding.length;
    for (const list of lists) checks[list] = checks[list].slice(0, most);
    checks.proof.forbidding = checks.proof.forbidding.slice(0, most);
    self.postMessage({ id, ok: true, checks, totals });
  } catch (error) {
    self.postMessage({ id, ok: false, message: error instanceof SambaError ? error.message : `the checks failed: ${error?.message ?? error}` });
  }
}

// Who goes where (samba.js's assign): seconds at a few thousand dancers.
async function assign(id, { choreography, kept }) {
  try {
    const solver = await solverReady;
    self.postMessage({ id, ok: true, ...solver.assign(choreography, kept) });
  } catch (error) {
    self.postMessage({ id, ok: false, message: error instanceof SambaError ? error.message : `the assignment failed: ${error?.message ?? error}` });
  }
}

async function reserve(bytes) {
  (await solverForSolving()).reserve(bytes);
}

self.onmessage = ({ data: { id, text, fault, validate: read, check: checked, assign: assigned, reserve: reserved } }) => {
  if (reserved !== undefined) {
    reserve(reserved);
    return;
  }
  if (assigned !== undefined) {
    assign(id, assigned);
    return;
  }
  if (read !== undefined) {
    validate(id, read);
    return;
  }
  if (checked !== undefined) {
    check(id, checked);
    return;
  }
  // Thrown here, outside any promise, an error reaches the page's worker.onerror as a real one does.
  FAULTS[fault]?.();
  if (fault === 'memory') takeAllMemory().then(() => solve(id, text));
  else solve(id, text);
};
