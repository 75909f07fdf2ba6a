// SPDX-License-Identifier: MIT
// main.js: wires the page together: the core's rules and validator, the piece first shown, the
// editor, the solver workers, and each part of the page. Exposes window.sambaApp for tests and
// measurements.
import { attachAddress } from './io/address.js';
import { attachExports } from './io/exports.js';
import { attachVideo } from './io/video.js';
import { attachAdvanced } from './panels/advanced.js';
import { attachAssign } from './panels/assign.js';
import { attachAudio } from './panels/audio.js';
import { attachCostDialog, attachDeleteConfirmation, attachKeysDialog, attachNewDialog } from './panels/dialogs.js';
import { SHORTCUTS, attachKeyboard } from './panels/keyboard.js';
import { attachLibraryDialog } from './panels/library-dialog.js';
import { attachRoster } from './panels/roster.js';
import { attachSelectionPanel } from './panels/selection-panel.js';
import { attachTimeline } from './panels/timeline.js';
import { attachToolbar } from './panels/toolbar.js';
import { attachWarnings } from './panels/warnings.js';
import { Editor } from './piece/editor.js';
import { attachHolds } from './piece/holds.js';
import { Library } from './piece/library.js';
import { Pieces, describe, firstPiece } from './piece/pieces.js';
import { attachStageUnits, centreLine } from './piece/stage-units.js';
import { attachTiming } from './piece/timing.js';
import { installRules, nameProblem, titleProblem } from './solver/rules.js';
import { createSolver, toResultFormat } from './solver/samba.js';
import { startSolverWorker } from './solver/solver-client.js';
import { Solving } from './solver/solving.js';
import { EditTimings } from './solver/stats.js';
import { ValidatorClient } from './solver/validator-client.js';
import { positionAt } from './stage/curves.js';
import { attachPlayback } from './stage/playback.js';
import { attachStageInput } from './stage/stage-input.js';
import { Stage } from './stage/stage.js';

// Every element with an id, by its id in camelCase (open-file: openFile).
const elements = Object.fromEntries(
  [...document.querySelectorAll('[id]')].map((element) => [element.id.replace(/-([a-z])/g, (_, letter) => letter.toUpperCase()), element]),
);

async function start() {
  // Links and files are read away from the page's thread, and pieces solved there: the workers
  // load their modules while the page loads its own, which gives the rules.
  const reader = new ValidatorClient();
  const solverWorkers = { first: startSolverWorker(false), full: startSolverWorker(true) };
  const core = await createSolver();
  installRules(core.rules);
  const confirmLarge = attachCostDialog(elements);
  const library = new Library();
  const first = await firstPiece(reader, confirmLarge, library);
  const editor = new Editor(first.choreography);
  const pieces = new Pieces(reader, editor, first, confirmLarge, library);
  editor.listen(({ status }) => {
    if (!status) return;
    elements.status.textContent = editor.status.text;
    elements.status.classList.toggle('problem', editor.status.problem);
  });

  const stage = new Stage(elements.stage, editor);
  const floor = attachStageUnits(elements, editor, stage, core);
  const timings = new EditTimings();
  const advanced = attachAdvanced(elements, editor);
  const progressView = {
    show(text) {
      elements.progressText.textContent = text;
      elements.progress.hidden = false;
    },
    hide() {
      elements.progress.hidden = true;
    },
  };
  const solving = new Solving(editor, stage, timings, (answer) => advanced.showResult(answer), progressView, solverWorkers);
  pieces.reading = (text) => solving.expect(text.length);
  elements.cancelSolve.addEventListener('click', () => {
    solving.cancel();
    elements.stage.focus();
  });
  const address = attachAddress(editor, {
    openFragment: (fragment) => pieces.openFragment(fragment),
    describe,
    drawn: () => solving.settled(),
    written: (choreography, link) => pieces.keep(choreography, link),
  });

  attachToolbar(elements, editor, core, {
    openExample: (id) => pieces.openExample(id),
    openFile: (file) => pieces.openFile(file),
    save: () => pieces.save(),
    async share() {
      let link;
      try {
        link = await address.share();
      } catch (error) {
        editor.warn(`The link could not be made: ${describe(error)}`);
        return;
      }
      try {
        await navigator.clipboard.writeText(link);
        editor.say('Link copied: it holds the whole piece.');
      } catch {
        editor.say('The address bar holds the link to this piece: copy it from there.');
      }
    },
    undo: () => editor.undo(),
    redo: () => editor.redo(),
  });
  attachLibraryDialog(elements, library, pieces, (title) => editor.retitle(title, (text) => titleProblem(core, text)));
  const making = attachNewDialog(elements, editor, () => floor.current(), reader, (text) => titleProblem(core, text), (choreography, description) => pieces.openNew(choreography, description));

  // ---- the stage, the timeline, the roster and the keys ----
  attachStageInput(stage, editor);
  attachTimeline(elements, editor, (t) => stage.placesAt(t));
  const timing = attachTiming(elements, editor, core);
  attachHolds(elements, editor);
  attachPlayback(stage, editor, elements.play, timing.duration);
  const audio = attachAudio(elements, editor, stage, core);
  const warnings = attachWarnings(elements, editor, stage, core, reader, () => floor.current());
  attachExports(elements, editor, stage, floor.current);
  attachVideo(elements, editor, stage, audio);
  const roster = attachRoster(elements, editor, () => solving.settled(), (name) => nameProblem(core, name));
  const deleteSelected = attachDeleteConfirmation(elements, editor);
  attachSelectionPanel(elements, editor, deleteSelected);
  const showKeys = attachKeysDialog(elements, SHORTCUTS);
  attachKeyboard(elements.stage, editor, {
    undo: () => editor.undo(),
    redo: () => editor.redo(),
    deleteSelected,
    showKeys,
    nameSelected: () => {
      if (editor.lead !== null) roster.focusName(editor.lead);
    },
    zoomIn: () => stage.zoomIn(),
    zoomOut: () => stage.zoomOut(),
    fit: () => stage.fit(),
    pan: (dx, dy) => stage.pan(dx, dy),
  });
  elements.addDancer.addEventListener('click', () => editor.addDancer());
  elements.mirror.addEventListener('click', () => {
    const { centre, axis } = centreLine(floor.current());
    editor.mirror(centre, axis);
  });
  const assigning = attachAssign(elements.assignPlaces, editor, reader);
  elements.zoomIn.addEventListener('click', () => stage.zoomIn());
  elements.zoomOut.addEventListener('click', () => stage.zoomOut());
  elements.zoomFit.addEventListener('click', () => stage.fit());

  stage.fit();
  solving.request();
  if (first.problem) editor.warn(first.problem, { untilCommit: true });
  else address.follow();

  Object.assign(window.sambaApp, {
    state: () => structuredClone(editor.choreography),
    result: () => (stage.result ? toResultFormat(stage.result) : null),
    // Dancer i's place at time t on the drawn choreography, as drawn (frame times included).
    positionAt: (i, t) => (stage.result ? positionAt(stage.result.frames, stage.result.n, i, t, stage.result.times) : null),
    selection: () => ({ dancer: editor.lead, dancers: [...editor.selection], pin: editor.pin, formation: editor.formation, time: editor.time, playing: editor.playing }),
    toScreen: (point) => stage.toPage(point),
    // The core's spacing and speed checks of the result drawn (warnings.js), or null.
    checks: () => structuredClone(warnings.report()),
    // Seconds into the music now while it plays, else null (audio.js).
    audioPosition: () => audio.position(),
    view: () => ({ scale: stage.view.scale, offset: [...stage.view.offset] }),
    // The names drawn beside the marks at the last drawing: [{dancer, text, rect}] in canvas pixels.
    drawnNames: () => structuredClone(stage.drawnNames),
    // Resolves once every requested computation has been answered and drawn, and the address
    // holds the piece.
    settled: () =>
      Promise.all([assigning.settled(), making.settled()])
        .then(() => solving.settled())
        .then(() => Promise.all([address.written(), warnings.settled()])),
    // Times from an edit to the first drawing of its paths, and to the steadied choreography's.
    stats: () => ({
      editToDrawMilliseconds: timings.samples.at(-1)?.fromEvent ?? null,
      editToDrawSamples: timings.samples.map(({ fromEvent }) => fromEvent),
      editsDrawn: timings.firstDrawings,
      handledToDrawSamples: timings.samples.map(({ fromHandling }) => fromHandling),
      editToFullDrawSamples: timings.fullSamples.map(({ fromEvent }) => fromEvent),
      handledToFullDrawSamples: timings.fullSamples.map(({ fromHandling }) => fromHandling),
      drawSamples: [...stage.drawMilliseconds],
      drawings: structuredClone(stage.drawings),
      solveMilliseconds: stage.result?.milliseconds ?? null,
      passes: stage.result?.passes ?? null,
    }),
    // The drawn answer's solver module: its memory in bytes, the JS values it holds.
    solverMemory: () => ({ bytes: stage.result?.memoryBytes ?? null, handles: stage.result?.liveHandles ?? null }),
    // Hooks for the tests: both workers fail as asked (worker.js) until forceSolverFault(null), a
    // worker's silence budget, how many times the workers were replaced.
    forceSolverFault: (fault) => {
      solving.first.fault = fault;
      solving.full.fault = fault;
    },
    setSolverBudget: (milliseconds) => {
      solving.first.budgetMs = milliseconds;
      solving.full.budgetMs = milliseconds;
    },
    solverRestarts: () => solving.first.restarts + solving.full.restarts,
  });
  await solving.settled();
}

window.sambaApp = {};
window.sambaApp.ready = start();
// Offline after the first visit (service-worker.js); a page opened from a file has no worker.
if ('serviceWorker' in navigator && location.protocol.startsWith('http')) {
  window.sambaApp.offlineReady = navigator.serviceWorker.register('service-worker.js').then(() => navigator.serviceWorker.ready);
}
