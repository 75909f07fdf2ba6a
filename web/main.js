// main.js: wires the page together: state and history, the solver worker, drawing, input, sharing
// and files. Exposes window.sambaApp for tests and measurements.
import { createSolver, SambaError, toResultFormat } from './samba.js';
import { SolverClient } from './solver-client.js';
import { StageView, drawConvergence } from './render.js';
import { attachInteraction } from './interaction.js';
import {
  History,
  MOTIONS,
  STAGE,
  addDancer,
  changeSettings,
  dancerName,
  deleteDancer,
  hasLink,
  motionProblem,
  moveDancer,
  renameDancer,
  toggleLink,
  withDefaults,
} from './state.js';
import { EXAMPLES, example } from './examples.js';
import { decodeFragment, encodeFragment, hasChoreography } from './share.js';
import { readChosenFile, saveFile } from './files.js';

const DEFAULT_EXAMPLE = 'figure-4';
const PLAY_MILLISECONDS = 4000;
const NEW_DANCER_TRAVEL = 120; // stage units between a new dancer's start and end
const LATENCY_SAMPLES_KEPT = 500;

const $ = (id) => document.getElementById(id);
const elements = {
  canvas: $('stage'),
  example: $('example'),
  undo: $('undo'),
  redo: $('redo'),
  delete: $('delete'),
  link: $('link'),
  share: $('share'),
  save: $('save'),
  open: $('open'),
  openFile: $('open-file'),
  play: $('play'),
  time: $('time'),
  timeLabel: $('time-label'),
  status: $('status'),
  motion: $('motion'),
  motionNote: $('motion-note'),
  radius: $('radius'),
  radiusLabel: $('radius-label'),
  frames: $('frames'),
  spread: $('spread'),
  schedule: $('schedule'),
  dancerNone: $('dancer-none'),
  dancerNameLabel: $('dancer-name-label'),
  dancerName: $('dancer-name'),
  convergence: $('convergence'),
  stats: $('stats'),
};

const view = new StageView(elements.canvas);
let validator = null;
let solverClient = null;
let edits = null;
let previewing = false; // a drag or slider move is in progress: one history entry for all of it
let shown = null; // the drawn answer: {id, n, frames, passes, error, history, milliseconds}
let selected = null;
let previousSelected = null;
let hovered = null;
let time = null; // the time shown by playback or the slider, null before either is used
let playing = false;
let drawRequested = false;
let latencyToRecord = null; // performance.now() of the edit whose answer awaits drawing
const latencies = [];
let settledWaiters = [];
let fragmentWrites = Promise.resolve();

function showStatus(text) {
  elements.status.textContent = text;
  elements.status.classList.remove('problem');
}

function showProblem(text) {
  elements.status.textContent = text;
  elements.status.classList.add('problem');
}

function describe(error) {
  return error instanceof SambaError ? error.message : `unexpected failure (${error?.message ?? error})`;
}

// ---- drawing ----

function requestDraw() {
  if (drawRequested) return;
  drawRequested = true;
  requestAnimationFrame(draw);
}

function draw() {
  drawRequested = false;
  view.draw({ choreography: edits.present, result: shown, time, selected, hovered });
  if (latencyToRecord !== null) {
    latencies.push(performance.now() - latencyToRecord);
    if (latencies.length > LATENCY_SAMPLES_KEPT) latencies.shift();
    latencyToRecord = null;
  }
  if (playing) advancePlayback();
  resolveSettledIfIdle();
}

function isIdle() {
  return solverClient.inFlight === null && solverClient.waiting === null && !drawRequested;
}

function resolveSettledIfIdle() {
  if (!isIdle()) return;
  const waiters = settledWaiters;
  settledWaiters = [];
  waiters.forEach((resolve) => resolve());
}

// ---- solving ----

function requestSolve(editTime = performance.now()) {
  solverClient.request(edits.present, { editTime });
}

function answered(answer) {
  if (!answer.ok) {
    if (answer.current) showProblem(`The choreography cannot be computed: ${answer.message}`);
    resolveSettledIfIdle();
    return;
  }
  // An answer for another group size belongs to an earlier choreography: it cannot be drawn over
  // this one.
  if (answer.n !== edits.present.start.length) return resolveSettledIfIdle();
  if (shown && answer.id < shown.id) return resolveSettledIfIdle();
  // Drawn even when superseded (a drag in progress): it is the newest computed choreography.
  shown = answer;
  latencyToRecord = answer.context.editTime;
  drawConvergence(elements.convergence, answer.history);
  elements.stats.textContent =
    `${answer.passes} passes · error ${answer.error.toPrecision(3)} · ${answer.milliseconds.toFixed(1)} ms`;
  requestDraw();
}

// ---- the link in the address bar ----

// mode 'push' makes a new browser history entry, 'replace' rewrites the current one. Writes are
// chained so an older, slower encoding never overwrites a newer one.
function writeFragment(mode) {
  const choreography = edits.present;
  fragmentWrites = fragmentWrites
    .then(async () => {
      const fragment = await encodeFragment(choreography);
      if (fragment === location.hash) return;
      if (mode === 'push') window.history.pushState(null, '', fragment);
      else window.history.replaceState(null, '', fragment);
    })
    .catch((error) => showProblem(`The link could not be updated: ${describe(error)}`));
  return fragmentWrites;
}

// Validates untrusted text with the core and returns the choreography in the app's shape.
function choreographyFromText(text) {
  return withDefaults(validator.validate(text).choreography);
}

async function openFragment(fragment) {
  try {
    const next = choreographyFromText(await decodeFragment(fragment));
    if (JSON.stringify(next) === JSON.stringify(edits.present)) return;
    stopPreview();
    edits.commit(next);
    clearSelection();
    afterChange();
  } catch (error) {
    showProblem(`This link cannot be opened: ${describe(error)}. Your last choreography is kept.`);
    writeFragment('replace');
  }
}

// ---- edits ----

function afterChange() {
  requestSolve();
  updateControls();
  requestDraw();
}

function commitEdit(next) {
  stopPreview();
  if (!edits.commit(next)) return;
  afterChange();
  writeFragment('push');
}

// A drag or a slider shows each intermediate state (recomputed and redrawn) but makes one undo step
// and one browser history entry.
function previewEdit(next, editTime) {
  edits.preview(next);
  requestSolve(editTime);
  requestDraw();
  writeFragment(previewing ? 'replace' : 'push');
  previewing = true;
}

function stopPreview() {
  if (!previewing) return;
  previewing = false;
  edits.commit(edits.present);
  updateControls();
}

function undo() {
  stopPreview();
  if (!edits.undo()) return;
  clearSelection();
  afterChange();
  writeFragment('push');
}

function redo() {
  stopPreview();
  if (!edits.redo()) return;
  clearSelection();
  afterChange();
  writeFragment('push');
}

function clearSelection() {
  selected = null;
  previousSelected = null;
  hovered = null;
  updateControls();
  requestDraw();
}

function select(dancer, { toggleLink: linkToggle }) {
  if (linkToggle && selected !== null && selected !== dancer) {
    const [a, b] = [selected, dancer];
    previousSelected = a;
    selected = b;
    commitEdit(toggleLink(edits.present, a, b));
    const linked = hasLink(edits.present, a, b);
    showStatus(`${dancerName(edits.present, a)} and ${dancerName(edits.present, b)} ${linked ? 'now hold hands' : 'no longer hold hands'}.`);
  } else if (dancer !== selected) {
    previousSelected = selected;
    selected = dancer;
  }
  updateControls();
  requestDraw();
}

function deleteSelected() {
  if (selected === null) return;
  if (edits.present.start.length === 1) {
    showProblem('A choreography keeps at least one dancer.');
    return;
  }
  const name = dancerName(edits.present, selected);
  const next = deleteDancer(edits.present, selected);
  clearSelection();
  commitEdit(next);
  showStatus(`Deleted ${name}.`);
}

function addDancerAt([x, y]) {
  const start = [Math.min(Math.max(x, 0), STAGE.width), Math.min(Math.max(y, 0), STAGE.height)];
  const endX = start[0] + NEW_DANCER_TRAVEL <= STAGE.width ? start[0] + NEW_DANCER_TRAVEL : start[0] - NEW_DANCER_TRAVEL;
  commitEdit(addDancer(edits.present, start, [endX, start[1]]));
  previousSelected = selected;
  selected = edits.present.start.length - 1;
  showStatus(`Added ${dancerName(edits.present, selected)}: drag its filled circle to where it ends.`);
  updateControls();
}

function hitTest([px, py], reach) {
  const choreography = edits.present;
  let best = null;
  let bestDistance = reach;
  for (let i = choreography.start.length - 1; i >= 0; --i) {
    for (const which of ['end', 'start']) {
      const [x, y] = view.toCanvas(choreography[which][i]);
      const distance = Math.hypot(px - x, py - y);
      if (distance < bestDistance) {
        best = { dancer: i, which };
        bestDistance = distance;
      }
    }
  }
  return best;
}

// ---- playback ----

let playbackClock = null;

function setTime(value) {
  time = value;
  elements.time.value = String(Math.round(value * 1000));
  elements.timeLabel.textContent = `t = ${value.toFixed(2)}`;
  requestDraw();
}

function togglePlay() {
  playing = !playing;
  elements.play.textContent = playing ? 'Pause' : 'Play';
  if (playing) {
    if (time === null || time >= 1) setTime(0);
    playbackClock = performance.now();
    requestDraw();
  }
}

function advancePlayback() {
  const now = performance.now();
  const next = time + (now - playbackClock) / PLAY_MILLISECONDS;
  playbackClock = now;
  if (next >= 1) {
    setTime(1);
    togglePlay();
  } else {
    setTime(next);
  }
}

// ---- controls ----

function updateControls() {
  const choreography = edits.present;
  const n = choreography.start.length;
  const { settings } = choreography;
  elements.undo.disabled = !edits.canUndo;
  elements.redo.disabled = !edits.canRedo;
  for (const option of elements.motion.options) {
    const problem = motionProblem(option.value, n);
    option.disabled = problem !== '';
    option.title = problem;
  }
  elements.motion.value = settings.motion;
  const unavailable = MOTIONS.filter((motion) => motionProblem(motion, n));
  elements.motionNote.textContent = unavailable.length
    ? `With ${n} dancer${n === 1 ? '' : 's'}: ${unavailable.map((motion) => motionProblem(motion, n)).join('; ')}.`
    : '';
  elements.radius.value = String(settings.radius);
  elements.radiusLabel.textContent = String(settings.radius);
  elements.frames.value = String(settings.frames);
  elements.spread.value = String(settings.spread);
  elements.schedule.value = settings.schedule;
  elements.delete.disabled = selected === null;
  const pair = selected !== null && previousSelected !== null && selected !== previousSelected;
  elements.link.disabled = !pair;
  elements.link.textContent = pair && hasLink(choreography, selected, previousSelected) ? 'Unlink' : 'Link';
  elements.dancerNone.hidden = selected !== null;
  elements.dancerNameLabel.hidden = selected === null;
  if (selected !== null && document.activeElement !== elements.dancerName) {
    elements.dancerName.value = choreography.dancers[selected].name;
    elements.dancerName.placeholder = dancerName(choreography, selected);
  }
}

function readInteger(input, low, high) {
  const value = Math.round(Number(input.value));
  return Number.isFinite(value) ? Math.min(Math.max(value, low), high) : null;
}

function wireControls() {
  for (const { id, title } of EXAMPLES) elements.example.add(new Option(title, id));
  elements.example.addEventListener('change', () => {
    clearSelection();
    commitEdit(example(elements.example.value));
    showStatus(`Loaded “${elements.example.selectedOptions[0].text}”.`);
  });
  elements.undo.addEventListener('click', undo);
  elements.redo.addEventListener('click', redo);
  elements.delete.addEventListener('click', deleteSelected);
  elements.link.addEventListener('click', () => {
    if (selected !== null && previousSelected !== null && selected !== previousSelected) select(previousSelected, { toggleLink: true });
  });
  elements.play.addEventListener('click', togglePlay);
  elements.time.addEventListener('input', () => {
    if (playing) togglePlay();
    setTime(Number(elements.time.value) / 1000);
  });
  elements.motion.addEventListener('change', () => commitEdit(changeSettings(edits.present, { motion: elements.motion.value })));
  elements.schedule.addEventListener('change', () => commitEdit(changeSettings(edits.present, { schedule: elements.schedule.value })));
  elements.radius.addEventListener('input', () => {
    elements.radiusLabel.textContent = elements.radius.value;
    previewEdit(changeSettings(edits.present, { radius: Number(elements.radius.value) }), performance.now());
  });
  elements.radius.addEventListener('change', () => {
    stopPreview();
    writeFragment('replace');
  });
  elements.frames.addEventListener('change', () => {
    const frames = readInteger(elements.frames, 1, 2000);
    if (frames === null) updateControls();
    else commitEdit(changeSettings(edits.present, { frames }));
  });
  elements.spread.addEventListener('change', () => {
    const spread = readInteger(elements.spread, 1, 1000);
    if (spread === null) updateControls();
    else commitEdit(changeSettings(edits.present, { spread }));
  });
  elements.dancerName.addEventListener('change', () => {
    if (selected !== null) commitEdit(renameDancer(edits.present, selected, elements.dancerName.value));
  });
  elements.share.addEventListener('click', async () => {
    await writeFragment('replace');
    try {
      await navigator.clipboard.writeText(location.href);
      showStatus('Link copied: it holds the whole choreography.');
    } catch {
      showStatus('The address bar holds the link to this choreography: copy it from there.');
    }
  });
  elements.save.addEventListener('click', () => saveFile(edits.present));
  elements.open.addEventListener('click', () => elements.openFile.click());
  elements.openFile.addEventListener('change', async () => {
    const [file] = elements.openFile.files;
    elements.openFile.value = '';
    if (!file) return;
    try {
      const next = choreographyFromText(await readChosenFile(file));
      clearSelection();
      commitEdit(next);
      showStatus(`Opened ${file.name}.`);
    } catch (error) {
      showProblem(`This file cannot be opened: ${describe(error)}. Your choreography is kept.`);
    }
  });
  window.addEventListener('popstate', () => openFragment(location.hash));
  new ResizeObserver(() => {
    view.resize();
    requestDraw();
    if (shown) drawConvergence(elements.convergence, shown.history);
  }).observe(elements.canvas);

  attachInteraction(elements.canvas, view, {
    hitTest,
    select,
    clearSelection,
    // The event's own time stamp (performance.now()'s clock) also counts the wait before handling.
    dragMove: ({ dancer, which }, point, eventTime) => previewEdit(moveDancer(edits.present, dancer, which, point), eventTime),
    dragEnd: () => {
      stopPreview();
      writeFragment('replace');
    },
    addDancerAt,
    hover: (hit) => {
      if (hit?.dancer === hovered?.dancer && hit?.which === hovered?.which) return;
      hovered = hit;
      requestDraw();
    },
    deleteSelected,
    undo,
    redo,
    togglePlay,
  });
}

async function start() {
  validator = await createSolver();
  solverClient = new SolverClient(answered);
  let initial = example(DEFAULT_EXAMPLE);
  let problem = '';
  if (hasChoreography(location.hash)) {
    try {
      initial = choreographyFromText(await decodeFragment(location.hash));
    } catch (error) {
      problem = `This link cannot be opened: ${describe(error)}. Showing an example instead.`;
    }
  }
  edits = new History(initial);
  wireControls();
  view.resize();
  updateControls();
  if (problem) showProblem(problem);
  requestSolve();
  writeFragment('replace');
  await settled();
}

function settled() {
  return new Promise((resolve) => {
    settledWaiters.push(resolve);
    resolveSettledIfIdle();
  });
}

window.sambaApp = {
  ready: start(),
  state: () => structuredClone(edits.present),
  result: () => (shown ? toResultFormat(shown) : null),
  toScreen: (point) => {
    const box = elements.canvas.getBoundingClientRect();
    const [x, y] = view.toCanvas(point);
    return [box.left + x, box.top + y];
  },
  // Resolves once every requested computation has been answered and drawn.
  settled: () => settled().then(() => fragmentWrites),
  stats: () => ({
    editToDrawMilliseconds: latencies.at(-1) ?? null,
    editToDrawSamples: [...latencies],
    solveMilliseconds: shown?.milliseconds ?? null,
    passes: shown?.passes ?? null,
  }),
};
