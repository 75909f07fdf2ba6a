// main.js: wires the page together: state and history, the solver worker, drawing, input, sharing
// and files. Exposes window.sambaApp for tests and measurements.
import { createSolver, SambaError, toResultFormat } from './samba.js';
import { SolverClient } from './solver-client.js';
import { StageView, drawConvergence } from './render.js';
import { attachInteraction } from './interaction.js';
import { positionAt } from './curves.js';
import {
  FORMATION_TIME_STEP,
  History,
  MOTIONS,
  STAGE,
  addDancer,
  addFormation,
  addPin,
  changeSettings,
  dancerName,
  deleteDancer,
  deleteFormation,
  deletePin,
  hasLink,
  motionProblem,
  moveDancer,
  moveFormationPoint,
  movePin,
  renameDancer,
  retimeFormation,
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
const KEYFRAME_DRAG_THRESHOLD = 3; // CSS pixels a keyframe moves before a press becomes a retime
const KEYFRAME_ARROW_STEP = 0.01; // the time an arrow key moves a focused keyframe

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
  keyframes: $('keyframes'),
  playhead: $('playhead'),
  addFormation: $('add-formation'),
  deleteFormation: $('delete-formation'),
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
let selectedPin = null; // the index of the selected pin, or null
let formation = null; // the index of the key formation being edited, or null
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
  view.draw({ choreography: edits.present, result: shown, time, selected, hovered, selectedPin, formation });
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

// Undo and redo keep the key formation being edited when it still exists.
function stepHistory(step) {
  stopPreview();
  if (!step()) return;
  const editing = formation;
  clearSelection();
  if (editing !== null && editing < (edits.present.formations?.length ?? 0)) formation = editing;
  afterChange();
  writeFragment('push');
}

const undo = () => stepHistory(() => edits.undo());
const redo = () => stepHistory(() => edits.redo());

function clearSelection() {
  selected = null;
  previousSelected = null;
  selectedPin = null;
  formation = null;
  hovered = null;
  updateControls();
  requestDraw();
}

// A press on the stage: handles and key formation places select their dancer, a pin selects
// itself, a trajectory point selects nothing until it is dragged (which makes a pin). Returns
// whether the press starts a drag.
function press(hit, { toggleLink: linkToggle }) {
  if (hit.kind === 'pin') {
    selectedPin = hit.pin;
    selected = null;
    updateControls();
    requestDraw();
    return !linkToggle;
  }
  if (hit.kind === 'trajectory') return !linkToggle;
  selectedPin = null;
  select(hit.dancer, { toggleLink: linkToggle });
  return !linkToggle;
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
  if (selectedPin !== null) return deleteSelectedPin();
  if (selected === null) {
    if (formation !== null) deleteEditedFormation();
    return;
  }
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

function pinLabel(choreography, pin) {
  return `${dancerName(choreography, pin.dancer)} at t = ${pin.t.toFixed(2)}`;
}

function deleteSelectedPin() {
  const pin = edits.present.pins[selectedPin];
  if (!pin) return;
  const label = pinLabel(edits.present, pin);
  const next = deletePin(edits.present, selectedPin);
  selectedPin = null;
  commitEdit(next);
  showStatus(`Removed the pin of ${label}.`);
}

// Dragging a trajectory point makes a pin there (its dancer, its time) and moves it with the
// pointer; the first move creates it, so a drag that makes a pin is one undo step.
function dragMove(hit, point, eventTime) {
  const choreography = edits.present;
  if (hit.kind === 'handle') {
    if (hit.dancer < choreography.start.length) previewEdit(moveDancer(choreography, hit.dancer, hit.which, point), eventTime);
  } else if (hit.kind === 'formation') {
    if (choreography.formations?.[hit.formation] && hit.dancer < choreography.start.length)
      previewEdit(moveFormationPoint(choreography, hit.formation, hit.dancer, point), eventTime);
  } else if (hit.kind === 'pin') {
    if (choreography.pins[hit.pin]) previewEdit(movePin(choreography, hit.pin, point), eventTime);
  } else if (hit.kind === 'trajectory') {
    if (hit.dancer >= choreography.start.length) return;
    // The drag keeps this hit: from now on it drags the new pin.
    hit.kind = 'pin';
    hit.pin = choreography.pins.length;
    previewEdit(addPin(choreography, hit.dancer, hit.t, point), eventTime);
    selectedPin = hit.pin;
    selected = null;
    updateControls();
    showStatus(`Pinned ${pinLabel(edits.present, edits.present.pins[hit.pin])}: drag the diamond to move it, Delete removes it.`);
  }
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
  const consider = (point, hit) => {
    const [x, y] = view.toCanvas(point);
    const distance = Math.hypot(px - x, py - y);
    if (distance < bestDistance) {
      best = hit;
      bestDistance = distance;
    }
  };
  // The key formation being edited comes first, then pins, then start and end handles, then the
  // trajectories.
  const editing = formation !== null ? choreography.formations?.[formation] : null;
  if (editing) editing.at.forEach((point, i) => consider(point, { kind: 'formation', formation, dancer: i }));
  if (best) return best;
  choreography.pins.forEach((pin, p) => consider(pin.at, { kind: 'pin', pin: p, dancer: pin.dancer }));
  if (best) return best;
  for (let i = choreography.start.length - 1; i >= 0; --i) {
    for (const which of ['end', 'start']) {
      const [x, y] = view.toCanvas(choreography[which][i]);
      const distance = Math.hypot(px - x, py - y);
      if (distance < bestDistance) {
        best = { kind: 'handle', dancer: i, which };
        bestDistance = distance;
      }
    }
  }
  if (best) return best;
  const trajectory = shown && shown.n === choreography.start.length ? view.nearestOnTrajectory(shown, [px, py], reach) : null;
  return trajectory ? { kind: 'trajectory', ...trajectory } : null;
}

// ---- key formations and the timeline ----

// Every dancer's place at time t on the drawn choreography (straight from start to end when none
// is drawn yet).
function placesAt(t) {
  const choreography = edits.present;
  const n = choreography.start.length;
  if (shown && shown.n === n) return Array.from({ length: n }, (_, i) => positionAt(shown.frames, n, i, t, shown.times));
  return choreography.start.map(([x, y], i) => [x + (choreography.end[i][0] - x) * t, y + (choreography.end[i][1] - y) * t]);
}

// Times on the timeline's grid, as short decimals (0.35, not 0.35000000000000003).
const roundTime = (t) => Math.round(t / FORMATION_TIME_STEP) / Math.round(1 / FORMATION_TIME_STEP);

function editFormation(k) {
  if (playing) togglePlay();
  formation = k;
  selectedPin = null;
  setTime(edits.present.formations[k].t);
  updateControls();
}

function addFormationNow() {
  const t = Math.min(Math.max(roundTime(time ?? 0.5), FORMATION_TIME_STEP), 1 - FORMATION_TIME_STEP);
  const existing = (edits.present.formations ?? []).findIndex((keyFormation) => keyFormation.t === t);
  if (existing !== -1) {
    editFormation(existing);
    showStatus(`There is already a key formation at t = ${t.toFixed(3)}: it is selected.`);
    return;
  }
  const added = addFormation(edits.present, t, placesAt(t));
  if (!added) return;
  commitEdit(added.choreography);
  editFormation(added.index);
  showStatus(`Added a key formation at t = ${t.toFixed(2)}: drag its squares to change it, drag its keyframe to retime it.`);
}

function deleteEditedFormation() {
  if (formation === null || !edits.present.formations?.[formation]) return;
  const { t } = edits.present.formations[formation];
  const next = deleteFormation(edits.present, formation);
  formation = null;
  commitEdit(next);
  showStatus(`Deleted the key formation at t = ${t.toFixed(2)}.`);
}

// The keyframes: one button per key formation, placed at its time along the track.
function renderTimeline() {
  const formations = edits.present.formations ?? [];
  const track = elements.keyframes;
  const buttons = [...track.querySelectorAll('.keyframe')];
  for (let k = buttons.length; k < formations.length; ++k) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'keyframe';
    track.append(button);
    buttons.push(button);
  }
  buttons.slice(formations.length).forEach((button) => button.remove());
  formations.forEach(({ t }, k) => {
    const button = buttons[k];
    button.dataset.index = String(k);
    button.style.left = `${t * 100}%`;
    button.title = `Key formation at t = ${t.toFixed(3)}: click to edit, drag to retime, Delete removes it`;
    button.setAttribute('aria-label', `Key formation ${k + 1} at t = ${t.toFixed(3)}`);
    button.setAttribute('aria-pressed', String(k === formation));
    button.classList.toggle('selected', k === formation);
  });
  elements.deleteFormation.disabled = formation === null;
}

// The time under a pointer on the track: keyframes are placed in its padding box (inside its
// border), start at the left edge, end at the right.
function trackTime(clientX) {
  const track = elements.keyframes;
  const left = track.getBoundingClientRect().left + track.clientLeft;
  return Math.min(Math.max((clientX - left) / track.clientWidth, 0), 1);
}

function wireTimeline() {
  const track = elements.keyframes;
  let keyDrag = null;
  track.addEventListener('pointerdown', (event) => {
    if (!event.isPrimary || event.button > 0) return;
    const button = event.target.closest('.keyframe');
    if (!button) {
      // The empty track scrubs, like the time slider.
      if (playing) togglePlay();
      formation = null;
      setTime(trackTime(event.clientX));
      updateControls();
      return;
    }
    const k = Number(button.dataset.index);
    editFormation(k);
    track.setPointerCapture(event.pointerId);
    keyDrag = { pointerId: event.pointerId, k, x: event.clientX, moved: false };
  });
  track.addEventListener('pointermove', (event) => {
    if (!keyDrag || event.pointerId !== keyDrag.pointerId) return;
    if (!keyDrag.moved && Math.abs(event.clientX - keyDrag.x) < KEYFRAME_DRAG_THRESHOLD) return;
    keyDrag.moved = true;
    previewEdit(retimeFormation(edits.present, keyDrag.k, roundTime(trackTime(event.clientX))), event.timeStamp);
    setTime(edits.present.formations[keyDrag.k].t);
    renderTimeline();
  });
  const finish = (event) => {
    if (!keyDrag || event.pointerId !== keyDrag.pointerId) return;
    const { moved } = keyDrag;
    keyDrag = null;
    if (!moved) return;
    stopPreview();
    writeFragment('replace');
    showStatus(`The key formation is now at t = ${edits.present.formations[formation].t.toFixed(3)}.`);
  };
  track.addEventListener('pointerup', finish);
  track.addEventListener('pointercancel', finish);
  // Keyboard: Enter or Space selects a focused keyframe, arrows retime it, Delete removes it.
  track.addEventListener('click', (event) => {
    const button = event.target.closest('.keyframe');
    if (button && event.detail === 0) editFormation(Number(button.dataset.index));
  });
  track.addEventListener('keydown', (event) => {
    const button = event.target.closest('.keyframe');
    if (!button) return;
    const k = Number(button.dataset.index);
    if (event.key === 'Delete' || event.key === 'Backspace') {
      event.preventDefault();
      event.stopPropagation();
      formation = k;
      deleteEditedFormation();
    } else if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
      event.preventDefault();
      event.stopPropagation();
      const t = edits.present.formations[k].t + (event.key === 'ArrowLeft' ? -KEYFRAME_ARROW_STEP : KEYFRAME_ARROW_STEP);
      commitEdit(retimeFormation(edits.present, k, roundTime(t)));
      editFormation(k);
      track.querySelectorAll('.keyframe')[k]?.focus();
    }
  });
  elements.addFormation.addEventListener('click', addFormationNow);
  elements.deleteFormation.addEventListener('click', deleteEditedFormation);
}

// ---- playback ----

let playbackClock = null;

function setTime(value) {
  time = value;
  elements.time.value = String(Math.round(value * 1000));
  elements.timeLabel.textContent = `t = ${value.toFixed(2)}`;
  elements.playhead.style.left = `${value * 100}%`;
  elements.playhead.hidden = false;
  requestDraw();
}

function togglePlay() {
  playing = !playing;
  elements.play.textContent = playing ? 'Pause' : 'Play';
  if (playing) {
    // Playback shows the whole dance moving, not the key formation being edited.
    if (formation !== null) {
      formation = null;
      updateControls();
    }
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
  if (formation !== null && formation >= (choreography.formations?.length ?? 0)) formation = null;
  if (selectedPin !== null && selectedPin >= choreography.pins.length) selectedPin = null;
  elements.delete.disabled = selected === null && selectedPin === null;
  elements.delete.textContent = selectedPin !== null ? 'Delete pin' : 'Delete dancer';
  renderTimeline();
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
    formation = null;
    setTime(Number(elements.time.value) / 1000);
    updateControls();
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

  wireTimeline();
  attachInteraction(elements.canvas, view, {
    hitTest,
    press,
    clearSelection,
    // The event's own time stamp (performance.now()'s clock) also counts the wait before handling.
    dragMove,
    dragEnd: () => {
      stopPreview();
      writeFragment('replace');
    },
    addDancerAt,
    hover: (hit) => {
      if (hit?.kind === hovered?.kind && hit?.dancer === hovered?.dancer && hit?.which === hovered?.which && hit?.t === hovered?.t) return;
      hovered = hit;
      elements.canvas.style.cursor = hit ? (hit.kind === 'trajectory' ? 'crosshair' : 'grab') : '';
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
  // Dancer i's place at time t on the drawn choreography, as drawn (frame times included).
  positionAt: (i, t) => (shown ? positionAt(shown.frames, shown.n, i, t, shown.times) : null),
  selection: () => ({ dancer: selected, pin: selectedPin, formation, time, playing }),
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
