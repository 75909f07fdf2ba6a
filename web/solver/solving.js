// SPDX-License-Identifier: MIT
// solving.js: every change of the piece computed and drawn. While the whole computation takes no
// longer than a frame (FAST_MS), each change is computed to the end in one worker, as it comes. A
// piece that takes longer (a hundred dancers) is answered first by a second worker with SAMBA's
// first pass only (at 100 dancers about half the time of the whole computation, which takes 17
// passes there), so the paths follow an edit at once; the whole computation follows, once the first
// answer of a finished edit is drawn (so that the two do not share the processor while the edit's
// first drawing is made) and for a gesture once it pauses, and its answer replaces the first's. A
// piece just opened gets the whole computation alone: none of its paths are drawn yet, and a first
// pass beside it would take a core from it; a crowd just opened (more than CROWD_DANCERS) has its
// places drawn first, and its computation starts after that drawing: beside the solver's threads on
// every core that drawing took the page's thread 45 to 70 ms at 1000 dancers, alone 35 to 47 (a
// page that draws nothing, hidden, has it start CROWD_DRAW_WAIT_MS after it was asked for); one of
// more than CROWD_AT_ONCE, whose computation takes seconds, starts it at once. While a large piece's
// text is read, the computation's worker maps the memory it will take (expect). An
// answer is drawn only when it is of the newest change drawn so far, or the full answer of the
// change drawn.
//
// A computation running longer than PROGRESS_AFTER_MS shows its progress (SAMBA's passes and
// error) with a Cancel button, until both workers are idle. A failed, stopped or cancelled
// computation leaves the last drawn paths in place, with a message; its worker is replaced
// (solver-client.js) and the next edit is computed as usual.
import { CROWD_DANCERS } from '../stage/curves.js';
import { SolverClient } from './solver-client.js';

// How long a gesture (a drag) pauses before the full computation of where it is starts; while it
// moves on, the full answers would be stale before they came.
const GESTURE_PAUSE_MS = 120;
// A whole computation at most this long is done for every change, without a first pass before.
const FAST_MS = 16;
// How long the stage waits for the first pass of a finished edit before it draws the edit without.
const FIRST_WAIT_MS = 50;
// How long a crowd just opened waits for its places to be drawn before its computation starts.
const CROWD_DRAW_WAIT_MS = 100;
// A crowd larger than this computes for seconds: its computation starts as it is opened, beside the
// drawing of its places.
const CROWD_AT_ONCE = 3000;
// While a piece's text of RESERVE_FROM_BYTES or more is read, the whole computation's worker maps the
// memory the computation will write: about MEMORY_PER_TEXT_BYTE bytes for each byte of text (a
// crowd's file takes about 110 bytes a dancer, its computation at the default 30 frames about 17 KB:
// 168 MB at 10,000 dancers), at most RESERVE_MOST_BYTES. 256 KiB is a crowd of about 2300.
const RESERVE_FROM_BYTES = 256 * 1024;
const MEMORY_PER_TEXT_BYTE = 150;
const RESERVE_MOST_BYTES = 256 * 1024 * 1024;
// How long a computation runs before its progress is shown.
export const PROGRESS_AFTER_MS = 200;

const NO_PROGRESS_VIEW = { show() {}, hide() {} };

export class Solving {
  // onResult(answer): a full answer was drawn (for the convergence plot and the figures).
  // progressView: {show(text), hide()}: the progress line and its Cancel button (main.js).
  // workers: {first, full}, solver workers already started (startSolverWorker), or new ones.
  constructor(editor, stage, timings, onResult, progressView = NO_PROGRESS_VIEW, workers = {}) {
    this.editor = editor;
    this.stage = stage;
    this.timings = timings;
    this.onResult = onResult;
    this.change = 0; // the number of the newest change requested
    this.requested = null;
    this.context = null; // the newest change's {change, timing, choreography}: a drawn result's `context`
    this.pauseTimer = null;
    this.awaitingFirst = null; // the change whose first answer the full computation waits for
    this.fullAfterDraw = false; // start the full computation after the next drawing
    this.fullMilliseconds = 0; // how long the last whole computation took
    this.toRecord = []; // the timings of answers drawn at the next drawing: [{timing, first, full}]
    this.settledWaiters = [];
    this.progressView = progressView;
    this.progressTimer = null;
    this.progressShown = false;
    this.lastPass = null; // {pass, error} of the newest progress heard
    const onProgress = (progress) => this.progressed(progress);
    this.first = new SolverClient((answer) => this.answered(answer, false), { onProgress, worker: workers.first });
    this.full = new SolverClient((answer) => this.answered(answer, true), { onProgress, threads: true, worker: workers.full });
    editor.listen(({ choreography, gesture, committed, opened }) => {
      if (choreography && editor.choreography !== this.requested) this.request({ gesture, opened });
      // A gesture's end commits the piece it last showed: compute it to the end now.
      else if (committed && this.pauseTimer !== null) this.requestFull();
    });
    stage.afterDraw.push(() => {
      const now = performance.now();
      this.toRecord.forEach(({ timing, first, full }) => this.timings.drawn(timing, { first, full }, now));
      this.toRecord = [];
      if (this.fullAfterDraw) this.requestFull();
      this.resolveIfIdle();
    });
  }

  request({ gesture = false, opened = false } = {}) {
    const choreography = this.editor.choreography;
    this.requested = choreography;
    this.context = { change: ++this.change, timing: this.timings.now(), choreography };
    if (opened && choreography.start.length > CROWD_DANCERS && choreography.start.length <= CROWD_AT_ONCE) {
      clearTimeout(this.pauseTimer);
      this.fullAfterDraw = true;
      // A hidden page draws nothing: the computation starts anyway, a little later.
      this.pauseTimer = setTimeout(() => this.requestFull(), CROWD_DRAW_WAIT_MS);
      this.stage.requestDraw();
      return;
    }
    if (opened || this.fullMilliseconds <= FAST_MS) {
      this.requestFull();
      return;
    }
    const { settings } = choreography;
    this.first.request({ ...choreography, settings: { ...settings, maxPasses: Math.min(settings.maxPasses, 1) } }, this.context);
    clearTimeout(this.pauseTimer);
    this.pauseTimer = null;
    this.fullAfterDraw = false;
    this.awaitingFirst = gesture ? null : this.context.change;
    if (!gesture) this.stage.hold(FIRST_WAIT_MS);
    if (gesture) this.pauseTimer = setTimeout(() => this.requestFull(), GESTURE_PAUSE_MS);
    this.followProgress();
  }

  requestFull() {
    clearTimeout(this.pauseTimer);
    this.pauseTimer = null;
    this.awaitingFirst = null;
    this.fullAfterDraw = false;
    this.full.request(this.requested, this.context);
    this.followProgress();
  }

  answered(answer, full) {
    const { stage, editor } = this;
    const shown = stage.result;
    const { change, timing } = answer.context;
    let drawn = false;
    if (full && answer.ok) this.fullMilliseconds = answer.milliseconds;
    if (!answer.ok) {
      // A cancel says so itself (cancel()); a replaced worker's failure is told even when a newer
      // edit waits, since that edit may fail the same way.
      if (answer.restarted && !answer.cancelled)
        editor.warn(`The paths cannot be computed: ${answer.message}. The paths drawn are the last that could be; your next edit is computed afresh.`);
      else if (!answer.restarted && full && answer.current) editor.warn(`The paths cannot be computed: ${answer.message}`);
    } else if (answer.n === editor.dancerCount) {
      // Drawn even when superseded (a drag in progress): it is the newest computed choreography.
      drawn = !shown || change > shown.change || (change === shown.change && full && !shown.full);
      if (drawn) {
        const first = !shown || change > shown.change;
        stage.setResult({ ...answer, change, full });
        if (first || full) this.toRecord.push({ timing, full, first });
        if (full) this.onResult(answer);
      }
    }
    if (!full && change === this.awaitingFirst) {
      if (drawn) this.fullAfterDraw = true;
      else this.requestFull();
    }
    this.followProgress();
    this.resolveIfIdle();
  }

  // A piece's text of `length` characters (bytes, for a crowd's file, which is ASCII) is being read
  // (a file or a link): a crowd's computation will need memory, which its worker maps meanwhile (the
  // reading takes another worker and core).
  expect(length) {
    if (length >= RESERVE_FROM_BYTES) this.full.reserve(Math.min(RESERVE_MOST_BYTES, MEMORY_PER_TEXT_BYTE * length));
  }

  // Stops every computation under way (their workers are replaced); the paths drawn stay.
  cancel() {
    if (!this.first.busy && !this.full.busy) return;
    clearTimeout(this.pauseTimer);
    this.pauseTimer = null;
    this.awaitingFirst = null;
    this.fullAfterDraw = false;
    this.first.cancel();
    this.full.cancel();
    this.editor.warn('Computing stopped: the paths drawn are of the piece before your last edits. Your next edit is computed again.');
    this.followProgress();
    this.resolveIfIdle();
  }

  progressed(progress) {
    this.lastPass = progress;
    if (this.progressShown) this.showProgress();
  }

  showProgress() {
    const pass = this.lastPass;
    this.progressView.show(pass ? `Computing the paths: pass ${pass.pass}, steadiness error ${pass.error.toPrecision(3)}` : 'Computing the paths…');
  }

  // Shows the progress once a computation has run PROGRESS_AFTER_MS, hides it once none runs.
  followProgress() {
    clearTimeout(this.progressTimer);
    this.progressTimer = null;
    const running = [this.first.inFlight, this.full.inFlight].filter(Boolean);
    if (running.length === 0) {
      this.progressShown = false;
      this.lastPass = null;
      this.progressView.hide();
      return;
    }
    if (this.progressShown) return;
    const ranFor = performance.now() - Math.min(...running.map((job) => job.postedAt));
    if (ranFor >= PROGRESS_AFTER_MS) {
      this.progressShown = true;
      this.showProgress();
    } else this.progressTimer = setTimeout(() => this.followProgress(), PROGRESS_AFTER_MS - ranFor);
  }

  get idle() {
    const clientIdle = (client) => client.inFlight === null && client.waiting === null;
    const fullToCome = this.pauseTimer !== null || this.awaitingFirst !== null || this.fullAfterDraw;
    return clientIdle(this.first) && clientIdle(this.full) && !fullToCome && !this.stage.drawRequested;
  }

  resolveIfIdle() {
    if (!this.idle) return;
    const waiters = this.settledWaiters;
    this.settledWaiters = [];
    waiters.forEach((resolve) => resolve());
  }

  // Resolves once every requested computation has been answered and drawn.
  settled() {
    return new Promise((resolve) => {
      this.settledWaiters.push(resolve);
      this.resolveIfIdle();
    });
  }
}
