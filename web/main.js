// main.js: wires the page together: the core's rules and validator, the piece first shown, the
// editor, the solver workers, and each part of the page. Exposes window.sambaApp for tests and
// measurements.
import { attachAddress } from './address.js';
import { attachAdvanced } from './advanced.js';
import { positionAt } from './curves.js';
import { attachDeleteConfirmation, attachKeysDialog, attachNewDialog } from './dialogs.js';
import { Editor } from './editor.js';
import { EXAMPLES, example } from './examples.js';
import { fileNameFor, readChosenFile, readChoreography, saveFile } from './files.js';
import { SHORTCUTS, attachKeyboard } from './keyboard.js';
import { attachPlayback } from './playback.js';
import { attachRoster } from './roster.js';
import { installRules } from './rules.js';
import { SambaError, createSolver, toResultFormat } from './samba.js';
import { attachSelectionPanel } from './selection-panel.js';
import { decodeFragment, hasChoreography } from './share.js';
import { Solving } from './solving.js';
import { Stage } from './stage.js';
import { attachStageInput } from './stage-input.js';
import { EditTimings } from './stats.js';
import { attachTimeline } from './timeline.js';
import { attachToolbar } from './toolbar.js';

const DEFAULT_EXAMPLE = 'figure-4';

// Every element with an id, by its id in camelCase (open-file: openFile).
const elements = Object.fromEntries(
  [...document.querySelectorAll('[id]')].map((element) => [element.id.replace(/-([a-z])/g, (_, letter) => letter.toUpperCase()), element]),
);

function describe(error) {
  return error instanceof SambaError ? error.message : `unexpected failure (${error?.message ?? error})`;
}

async function start() {
  const validator = await createSolver();
  installRules(validator.rules);
  const exampleNamed = (id) => EXAMPLES.find((entry) => entry.id === id) ?? EXAMPLES[0];
  let piece = { title: `Example: ${exampleNamed(DEFAULT_EXAMPLE).title}`, fileName: `${DEFAULT_EXAMPLE}.samba.json` };
  let initial = example(DEFAULT_EXAMPLE);
  let problem = '';
  if (hasChoreography(location.hash)) {
    try {
      initial = readChoreography(validator, await decodeFragment(location.hash));
      piece = { title: 'Shared piece', fileName: fileNameFor('shared piece') };
    } catch (error) {
      problem = `This link cannot be opened: ${describe(error)}. Showing an example instead; the link stays in the address bar until your next edit.`;
    }
  }

  const editor = new Editor(initial);
  const showPiece = (next) => {
    piece = next;
    elements.piece.textContent = piece.title;
  };
  showPiece(piece);
  editor.listen(({ status }) => {
    if (!status) return;
    elements.status.textContent = editor.status.text;
    elements.status.classList.toggle('problem', editor.status.problem);
  });

  const stage = new Stage(elements.stage, editor);
  const timings = new EditTimings();
  const advanced = attachAdvanced(elements, editor);

  const solving = new Solving(editor, stage, timings, (answer) => advanced.showResult(answer));

  // Every dancer's place at time t on the drawn paths (straight from start to end before any).
  const placesAt = (t) => {
    const { choreography } = editor;
    const result = stage.usableResult;
    if (result) return choreography.start.map((_, i) => positionAt(result.frames, result.n, i, t, result.times));
    return choreography.start.map(([x, y], i) => [x + (choreography.end[i][0] - x) * t, y + (choreography.end[i][1] - y) * t]);
  };

  // ---- opening pieces ----
  function openPiece(next, message, title, fileName = fileNameFor(title)) {
    editor.open(next, message);
    showPiece({ title, fileName });
  }
  async function openFragment(fragment) {
    if (!hasChoreography(fragment)) return;
    try {
      const next = readChoreography(validator, await decodeFragment(fragment));
      if (JSON.stringify(next) === JSON.stringify(editor.choreography)) return;
      openPiece(next, 'Opened the piece in the link.', 'Shared piece');
    } catch (error) {
      editor.warn(`This link cannot be opened: ${describe(error)}. Your piece is kept; the link stays in the address bar until your next edit.`, { untilCommit: true });
    }
  }
  const address = attachAddress(editor, { openFragment, describe, drawn: () => solving.settled() });

  attachToolbar(elements, editor, {
    openExample(id) {
      const { title } = exampleNamed(id);
      openPiece(example(id), `Opened the example “${title}”.`, `Example: ${title}`, `${id}.samba.json`);
    },
    async openFile(file) {
      try {
        const next = readChoreography(validator, await readChosenFile(file));
        openPiece(next, `Opened ${file.name}.`, file.name, file.name);
      } catch (error) {
        editor.warn(`This file cannot be opened: ${describe(error)}. Your piece is unchanged.`);
      }
    },
    save() {
      saveFile(editor.choreography, piece.fileName);
      editor.say(`Saved the piece as “${piece.fileName}” (in your downloads).`);
    },
    async share() {
      await address.follow();
      try {
        await navigator.clipboard.writeText(location.href);
        editor.say('Link copied: it holds the whole piece.');
      } catch {
        editor.say('The address bar holds the link to this piece: copy it from there.');
      }
    },
    undo: () => editor.undo(),
    redo: () => editor.redo(),
  });
  attachNewDialog(elements, (next, description) => openPiece(next, `New piece: ${description}. Undo brings back the piece before.`, 'New piece'));

  // ---- the stage, the timeline, the roster and the keys ----
  attachStageInput(stage, editor);
  attachTimeline(elements, editor, placesAt);
  attachPlayback(stage, editor, elements.play);
  const roster = attachRoster(elements, editor, () => solving.settled());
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
  });
  elements.addDancer.addEventListener('click', () => editor.addDancer());
  elements.zoomIn.addEventListener('click', () => stage.zoomIn());
  elements.zoomOut.addEventListener('click', () => stage.zoomOut());
  elements.zoomFit.addEventListener('click', () => stage.fit());

  stage.fit();
  solving.request();
  if (problem) editor.warn(problem, { untilCommit: true });
  else address.follow();

  Object.assign(window.sambaApp, {
    state: () => structuredClone(editor.choreography),
    result: () => (stage.result ? toResultFormat(stage.result) : null),
    // Dancer i's place at time t on the drawn choreography, as drawn (frame times included).
    positionAt: (i, t) => (stage.result ? positionAt(stage.result.frames, stage.result.n, i, t, stage.result.times) : null),
    selection: () => ({ dancer: editor.lead, dancers: [...editor.selection], pin: editor.pin, formation: editor.formation, time: editor.time, playing: editor.playing }),
    toScreen: (point) => stage.toPage(point),
    view: () => ({ scale: stage.view.scale, offset: [...stage.view.offset] }),
    // The names drawn beside the marks at the last drawing: [{dancer, text, rect}] in canvas pixels.
    drawnNames: () => structuredClone(stage.drawnNames),
    // Resolves once every requested computation has been answered and drawn, and the address
    // holds the piece.
    settled: () => solving.settled().then(() => address.written()),
    // Times from an edit to the first drawing of its paths, and to the steadied choreography's.
    stats: () => ({
      editToDrawMilliseconds: timings.samples.at(-1)?.fromEvent ?? null,
      editToDrawSamples: timings.samples.map(({ fromEvent }) => fromEvent),
      handledToDrawSamples: timings.samples.map(({ fromHandling }) => fromHandling),
      editToFullDrawSamples: timings.fullSamples.map(({ fromEvent }) => fromEvent),
      handledToFullDrawSamples: timings.fullSamples.map(({ fromHandling }) => fromHandling),
      drawSamples: [...stage.drawMilliseconds],
      solveMilliseconds: stage.result?.milliseconds ?? null,
      passes: stage.result?.passes ?? null,
    }),
  });
  await solving.settled();
}

window.sambaApp = {};
window.sambaApp.ready = start();
