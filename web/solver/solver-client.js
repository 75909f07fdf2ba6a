// SPDX-License-Identifier: MIT
// solver-client.js: the page's side of the solver worker. Every edit calls request(); while the
// worker is busy only the newest request waits (older waiting ones are superseded), so a fast drag
// never builds a queue. Each answer says whether it belongs to the newest request (`current`); an
// answer to a superseded request is still passed on so a drag shows progress, and the caller
// decides what to draw.
//
// A worker that fails is replaced: when an error escapes it, when it says its module is spent
// (out of memory, a trap), when it sends no word (an answer or a pass) for budgetMs, or when the
// computation is cancelled, it is terminated and a fresh one started; the request in flight is
// answered {ok: false, message, restarted: true} (cancelled: true when cancelled) and the waiting
// one goes to the new worker.

import { THREADED_WORKER_NAME } from './samba.js';

// threads: the worker that shares a large computation's passes among the cores (samba.js).
export const startSolverWorker = (threads) =>
  new Worker(new URL('./worker.js', import.meta.url), { type: 'module', ...(threads ? { name: THREADED_WORKER_NAME } : {}) });

// How long a computation may go without reporting a pass before it is taken to hang.
export const SILENCE_BUDGET_MS = 30000;

export class SolverClient {
  // onAnswer(answer): an answer (see worker.js) with {current, context}. Options: onProgress({id,
  // pass, error, current, context}) while a SAMBA computation runs; createWorker makes the worker
  // (something with postMessage, terminate, onmessage and onerror), the solver's worker.js unless
  // another is given, with threads (see startSolverWorker) when `threads`; worker: one already
  // started to use first (its module loads while the page starts), a new one on each restart;
  // budgetMs as above.
  constructor(
    onAnswer,
    { onProgress = () => {}, threads = false, createWorker = () => startSolverWorker(threads), worker = createWorker(), budgetMs = SILENCE_BUDGET_MS } = {},
  ) {
    this.onAnswer = onAnswer;
    this.onProgress = onProgress;
    this.createWorker = createWorker;
    this.budgetMs = budgetMs;
    this.nextId = 1;
    this.latestId = 0;
    this.inFlight = null;
    this.waiting = null;
    this.watchdog = null;
    this.fault = null; // a fault (worker.js) for every request to carry while set: the tests' hook
    this.restarts = 0;
    this.start(worker);
  }

  start(worker = this.createWorker()) {
    // A terminated worker's last messages may still be queued: only the current worker is heard.
    worker.onmessage = ({ data }) => {
      if (worker === this.worker) this.heard(data);
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      if (worker === this.worker) this.fail(`the solver stopped with an error (${event.message || 'no message'})`);
    };
    this.worker = worker;
  }

  // Returns the request's id. `context` comes back with the answer (e.g. when the edit happened).
  request(choreography, context = {}) {
    const id = this.nextId++;
    this.latestId = id;
    const job = { id, text: JSON.stringify(solverInput(choreography)), context };
    if (this.inFlight === null) this.post(job);
    else this.waiting = job;
    return id;
  }

  post(job) {
    job.postedAt = performance.now();
    this.inFlight = job;
    const message = { id: job.id, text: job.text };
    if (this.fault) message.fault = this.fault;
    this.worker.postMessage(message);
    this.watch();
  }

  // (Re)starts the wait for the worker's next word.
  watch() {
    clearTimeout(this.watchdog);
    this.watchdog = setTimeout(() => this.fail(`the solver worked ${this.budgetMs / 1000} s without finishing a pass, and was stopped`), this.budgetMs);
  }

  heard(data) {
    const job = this.inFlight;
    if (data.progress) {
      if (job && job.id === data.id) {
        this.watch();
        this.onProgress({ id: data.id, ...data.progress, current: data.id === this.latestId, context: job.context });
      }
      return;
    }
    clearTimeout(this.watchdog);
    this.inFlight = null;
    if (data.restart) this.restart();
    this.postWaiting();
    if (!job || job.id !== data.id) return;
    this.onAnswer({ ...data, restarted: Boolean(data.restart), current: data.id === this.latestId, context: job.context });
  }

  // The worker is replaced and the request in flight answered with `message`.
  fail(message, { cancelled = false } = {}) {
    clearTimeout(this.watchdog);
    const job = this.inFlight;
    this.inFlight = null;
    this.restart();
    this.postWaiting();
    if (job) this.onAnswer({ id: job.id, ok: false, message, restarted: true, cancelled, current: job.id === this.latestId, context: job.context });
  }

  restart() {
    this.worker.terminate();
    ++this.restarts;
    this.start();
  }

  postWaiting() {
    if (!this.waiting) return;
    const next = this.waiting;
    this.waiting = null;
    this.post(next);
  }

  // Asks the worker to map `bytes` of memory for a computation to come (worker.js); no answer.
  reserve(bytes) {
    this.worker.postMessage({ reserve: bytes });
  }

  get busy() {
    return this.inFlight !== null || this.waiting !== null;
  }

  // Stops the computation in flight (its worker is replaced) and drops the waiting request.
  cancel() {
    this.waiting = null;
    if (this.inFlight) this.fail('cancelled', { cancelled: true });
  }
}

// Only what the solver reads: names, colours and links stay on the page; of the dancers, only which
// keep to straight lines, when any does.
function solverInput({ start, end, dancers, pins, formations, settings }) {
  const straight = dancers?.some((dancer) => dancer.straight);
  return { start, end, ...(straight ? { dancers: dancers.map((dancer) => (dancer.straight ? { straight: true } : {})) } : {}), pins, formations, settings };
}
