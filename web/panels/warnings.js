// SPDX-License-Identifier: MIT
// warnings.js: the spacing, speed, acceleration and stage warnings of the dance drawn (the core's
// checks, src/core/tools/checks.h, the same as `samba-choreo check` gives): every dancer that
// leaves the stage at its farthest from it (marked on the stage too: a red cross and a line to the
// edge), every pair closer than the spacing limit at its closest, every dancer faster than the
// speed limit at its fastest and every dancer accelerating more than the acceleration limit at its
// largest, listed with the dancers, the time and where on the stage in a performer's words;
// clicking one shows that time and selects those dancers, and marks the place on the stage (a red
// ring of the limit's size, dashed for a speed or an acceleration). Each is marked on the timeline
// (a red tick). Above them the proof line (proof.js): whether every pair stays apart, its pairs
// buttons that show them as a warning's does. The limits are the piece's (`limits`, metres, metres
// per second and metres per second squared), set here; the core checks a limit typed in. On a stage
// in feet (a football field) a speed is also given as drill software gives it: "N to 5", steps a
// count to five yards.
import { dancerName } from '../piece/dancers.js';
import { stageBox } from '../piece/stage-units.js';
import { areaWords, edgeWords } from '../piece/stage-words.js';
import { secondsPerCount, timeLabel, timingOf } from '../piece/timing.js';
import { rules } from '../solver/rules.js';
import { SambaError } from '../solver/samba.js';
import { positionAt } from '../stage/curves.js';
import { controlMessage } from './messages.js';
import { proofParts } from './proof.js';

const MARK_COLOR = '#d0021b';
// A crowd packed tighter than the limit has a warning for most of its pairs: the list and the
// timeline's ticks show the first ones of each kind, the summary counts them all.
const MOST_LISTED = 100;

// Five yards in metres: the distance between two yard lines of a football field.
export const FIVE_YARDS_METRES = 4.572;

// A speed as steps to 5 yards: a dancer covering `metresPerCount` a count takes N counts (N steps, a
// step a count) to cover five yards: "8 to 5". Null for a dancer standing still.
export function stepsToFive(metresPerCount) {
  const steps = FIVE_YARDS_METRES / metresPerCount;
  return metresPerCount > 0 && Number.isFinite(steps) ? `${Number(steps.toFixed(1))} to 5` : null;
}

// A speed as N to 5 on a stage in feet (a field), else null.
const toFiveOn = (choreography, perCount) => (choreography.stage?.unit === 'ft' ? stepsToFive(perCount) : null);

export function limitsOf(choreography) {
  return { ...rules().defaultLimits, ...choreography.limits };
}

// Where on the stage a warning is, in a performer's words (", downstage left"), or "".
function whereWords(stage, place) {
  const area = stage && place ? areaWords(stage, place) : '';
  return area ? `, ${area}` : '';
}

// The words of a warning, as text (names are the user's and reach the page only as text). stage:
// the stage the piece is on; place: where the warning is (warningPlace), for the stage's words.
export function describeWarning(choreography, warning, stage = null, place = null) {
  if (warning.edge) {
    const words = stage ? edgeWords(stage, warning.edge) : `past the ${warning.edge} edge`;
    return `${dancerName(choreography, warning.dancer)}: off the stage, ${warning.distance.toFixed(2)} m ${words}, at ${timeLabel(choreography, warning.t)}`;
  }
  if (warning.dancers) {
    const [a, b] = warning.dancers;
    return `${dancerName(choreography, a)} and ${dancerName(choreography, b)}: ${warning.distance.toFixed(2)} m apart at ${timeLabel(choreography, warning.t)}${whereWords(stage, place)}`;
  }
  if (warning.acceleration !== undefined)
    return `${dancerName(choreography, warning.dancer)}: ${warning.acceleration.toFixed(2)} m/s² at ${timeLabel(choreography, warning.t[1])}${whereWords(stage, place)}`;
  const middle = (warning.t[0] + warning.t[1]) / 2;
  const toFive = toFiveOn(choreography, warning.perCount);
  const figures = `${warning.speed.toFixed(2)} m/s (${warning.perCount.toFixed(2)} m a count${toFive ? `, ${toFive}` : ''})`;
  return `${dancerName(choreography, warning.dancer)}: ${figures} at ${timeLabel(choreography, middle)}${whereWords(stage, place)}`;
}

// The fastest speed of all: "2.29 m/s", on a field "2.29 m/s, 4 to 5".
export function fastestWords(choreography, { speed, perCount }) {
  const toFive = toFiveOn(choreography, perCount);
  return `${speed.toFixed(2)} m/s${toFive ? `, ${toFive}` : ''}`;
}

// The time a warning is about: the closest approach, the farthest off the stage, the middle of the
// fastest step, or the frame between the two steps of the largest acceleration.
export function warningTime(warning) {
  if (!Array.isArray(warning.t)) return warning.t;
  return warning.t.length === 3 ? warning.t[1] : (warning.t[0] + warning.t[1]) / 2;
}

export const warningDancers = (warning) => warning.dancers ?? [warning.dancer];

// Whether two pieces differ at most in their motion: the same places, dancers, stage, timing,
// limits and other settings (the same objects, as a change of motion leaves them).
function samePiece(a, b) {
  const fields = ['start', 'end', 'pins', 'formations', 'links', 'dancers', 'stage', 'timing', 'limits'];
  return fields.every((field) => a[field] === b[field]) && Object.keys({ ...a.settings, ...b.settings }).every((key) => key === 'motion' || a.settings[key] === b.settings[key]);
}

// core: the page's own module (samba.js's Solver), for limits typed in; reader: the worker that
// checks (validator-client.js).
export function attachWarnings(elements, editor, stage, core, reader, floor) {
  const { warningList, warningSummary, proof: proofLine, spacingLimit, speedLimit, accelerationLimit, speedSteps, keyframes: track } = elements;
  spacingLimit.max = String(rules().limits.maxSpacing);
  speedLimit.max = String(rules().limits.maxSpeed);
  accelerationLimit.max = String(rules().limits.maxAcceleration);
  let checked = { result: null, choreography: null };
  let report = null; // the core's checks of the result drawn, its lists cut to MOST_LISTED each
  let totals = null; // {spacing, speed, acceleration, offStage, forbidding}: how many of each the checks found
  let chosen = null; // the warning last clicked (one of report's)
  // The proof of the steadied paths last checked: shown beside the straight lines of the same piece
  // (Straight lines changes the motion alone).
  let steadied = null; // {choreography, proof}

  // The warnings listed: the first MOST_LISTED of each kind.
  const listed = () => (report ? [...report.offStage, ...report.spacing, ...report.speed, ...report.acceleration] : []);

  // Where a warning is on the drawn paths: the place off the stage, the pair's middle, the dancer.
  function warningPlace(warning) {
    const result = stage.usableResult;
    if (warning.at) return warning.at;
    if (!result) return null;
    const places = warningDancers(warning).map((i) => positionAt(result.frames, result.n, i, warningTime(warning), result.times));
    return [places.reduce((sum, p) => sum + p[0], 0) / places.length, places.reduce((sum, p) => sum + p[1], 0) / places.length];
  }
  const words = (warning) => describeWarning(editor.choreography, warning, floor(), warningPlace(warning));

  // The limits as typed in; on a stage in feet the speed limit also as marchers count it.
  function showLimits() {
    const limits = limitsOf(editor.choreography);
    if (document.activeElement !== spacingLimit) spacingLimit.value = String(limits.spacing);
    if (document.activeElement !== speedLimit) speedLimit.value = String(limits.speed);
    if (document.activeElement !== accelerationLimit) accelerationLimit.value = String(limits.acceleration);
    const toFive = floor()?.unit === 'ft' ? stepsToFive(limits.speed * secondsPerCount(timingOf(editor.choreography))) : null;
    speedSteps.textContent = toFive ? `(${limits.speed} m/s is ${toFive} at this tempo)` : '';
  }

  // Shows a pair (a warning, the proof's closest pair or a held pair): its time, its dancers
  // selected and its mark on the stage.
  function show(warning) {
    chosen = warning;
    editor.setTime(warningTime(warning));
    editor.select(warningDancers(warning));
    stage.requestDraw();
  }

  function renderProof() {
    if (!report) {
      proofLine.replaceChildren();
      proofLine.classList.remove('kept', 'broken');
      return;
    }
    const parts = proofParts(editor.choreography, report.proof, {
      forbiddingTotal: totals.forbidding,
      straightDrawn: editor.choreography.settings.motion === 'linear',
      steadied: steadied && samePiece(steadied.choreography, editor.choreography) ? steadied.proof.closest : null,
    });
    proofLine.classList.toggle('kept', report.proof.kept);
    proofLine.classList.toggle('broken', !report.proof.kept);
    proofLine.replaceChildren(
      ...parts.map(({ text, pick }) => {
        if (!pick) return document.createTextNode(text);
        const button = document.createElement('button');
        button.type = 'button';
        button.className = 'proof-pair';
        button.textContent = text;
        button.addEventListener('click', () => show(pick));
        return button;
      }),
    );
  }

  function renderList() {
    const { choreography } = editor;
    const list = listed();
    const total = totals ? totals.spacing + totals.speed + totals.acceleration + totals.offStage : 0;
    const limits = limitsOf(choreography);
    const hard = totals?.acceleration > 0 ? `, ${totals.acceleration} accelerating too hard` : '';
    warningSummary.textContent = !report
      ? 'Checked once the paths are computed.'
      : total === 0
        ? `No pair closer than ${limits.spacing} m, nobody faster than ${limits.speed} m/s or accelerating more than ${limits.acceleration} m/s², everyone on the stage (fastest: ${fastestWords(choreography, report.fastest)}).`
        : `${totals.offStage > 0 ? `${totals.offStage} off the stage, ` : ''}${totals.spacing} too close, ${totals.speed} too fast${hard}.`;
    renderProof();
    if (list.length < total) warningSummary.textContent += ` The first ${MOST_LISTED} of each are listed.`;
    // Each warning's words once, for its item and its mark on the time track.
    const described = list.map(words);
    warningList.replaceChildren(
      ...list.map((warning, k) => {
        const item = document.createElement('li');
        const button = document.createElement('button');
        button.type = 'button';
        button.className = warning.edge ? 'warning off-stage' : warning.dancers ? 'warning spacing' : warning.acceleration !== undefined ? 'warning acceleration' : 'warning speed';
        button.textContent = described[k];
        button.addEventListener('click', () => show(warning));
        item.append(button);
        return item;
      }),
    );
    track.querySelectorAll('.warning-mark').forEach((mark) => mark.remove());
    track.append(
      ...list.map((warning, k) => {
        const mark = document.createElement('div');
        mark.className = 'warning-mark';
        mark.style.left = `${warningTime(warning) * 100}%`;
        mark.title = described[k];
        // The track scrubs to the pointer as it goes down; the click then shows the warning itself.
        mark.addEventListener('click', () => show(warning));
        return mark;
      }),
    );
  }

  // Checks the result drawn when it or the piece changed since the last check, in the reader's
  // worker (a crowd's checks take seconds): one check at a time, then the newest one asked for.
  // Not during a gesture (a drag): its checks would be stale before they came, and would take a
  // processor core from the drawing and the solver all along; the piece it ends on is checked. Only
  // steadied paths are checked, not SAMBA's first pass drawn before them: a crowd's checks would
  // take a core from the steadied paths being computed. Nor paths drawn for an earlier piece
  // (Steadied chosen, the straight lines still drawn): the line would give their figures as the
  // new piece's.
  let checking = false;
  let answered = Promise.resolve(); // settles once the newest result drawn is checked and listed
  function check() {
    const result = stage.usableResult;
    const { choreography } = editor;
    if (editor.history.previewing || (result && (!result.full || result.context.choreography !== choreography))) return;
    if (result === checked.result && choreography === checked.choreography) return;
    checked = { result, choreography };
    chosen = null;
    if (!checking) answered = checkNewest();
  }

  async function checkNewest() {
    checking = true;
    try {
      for (;;) {
        const asked = checked;
        const answer = asked.result
          ? await reader.check(asked.choreography, asked.result, MOST_LISTED).catch((error) => {
              if (!(error instanceof SambaError)) throw error;
              return { checks: null, totals: null };
            })
          : { checks: null, totals: null };
        if (asked !== checked) continue;
        report = answer.checks;
        totals = answer.totals;
        if (report && asked.choreography.settings.motion !== 'linear') steadied = { choreography: asked.choreography, proof: report.proof };
        renderList();
        stage.requestDraw();
        return;
      }
    } finally {
      checking = false;
    }
  }

  // Every dancer off the stage: a red cross at its farthest place and a line to the stage's edge.
  function drawOffStage() {
    if (!report || report.offStage.length === 0 || !stage.usableResult) return;
    const { context, ratio } = stage.renderer;
    const { view } = stage;
    const box = floor() && stageBox(floor());
    context.save();
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.strokeStyle = MARK_COLOR;
    context.lineWidth = 2;
    context.beginPath();
    for (const { at } of report.offStage) {
      const [x, y] = view.toCanvas(at);
      context.moveTo(x - 6, y - 6);
      context.lineTo(x + 6, y + 6);
      context.moveTo(x + 6, y - 6);
      context.lineTo(x - 6, y + 6);
      if (!box) continue;
      const edge = view.toCanvas([Math.min(Math.max(at[0], box.left), box.right), Math.min(Math.max(at[1], box.top), box.bottom)]);
      context.moveTo(x, y);
      context.lineTo(...edge);
    }
    context.stroke();
    context.restore();
  }

  // The mark of the warning clicked on the stage, drawn over each drawing (marks of every warning
  // would hide the dancers' own in a crowded piece).
  function drawMarks() {
    const result = stage.usableResult;
    if (!report || !result || chosen === null) return;
    const { context, ratio } = stage.renderer;
    const { view } = stage;
    const metresPerUnit = report.units.metresPerFileUnit;
    context.save();
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.strokeStyle = MARK_COLOR;
    const warning = chosen;
    const [x, y] = view.toCanvas(warningPlace(warning));
    const radius = Math.max((limitsOf(editor.choreography).spacing / metresPerUnit / 2) * view.scale, 10);
    context.lineWidth = 3;
    context.setLineDash(warning.dancers ? [] : [4, 3]);
    context.beginPath();
    context.arc(x, y, radius, 0, 2 * Math.PI);
    context.stroke();
    context.restore();
  }

  stage.afterDraw.push(() => {
    check();
    drawOffStage();
    drawMarks();
  });
  editor.listen((changes) => {
    if (changes.choreography) showLimits();
  });
  showLimits();
  renderList();

  // A limit typed in: checked by the core; a bad one is refused with its message and put back.
  function setLimit(input, field) {
    const value = Number(input.value);
    const next = { ...editor.choreography, limits: { ...limitsOf(editor.choreography), [field]: input.value.trim() === '' ? NaN : value } };
    try {
      core.validate(JSON.stringify(next, (key, v) => (Number.isNaN(v) ? 'not a number' : v)));
    } catch (error) {
      editor.warn(`${controlMessage(error.message)}: it stays at ${limitsOf(editor.choreography)[field]}.`);
      input.value = String(limitsOf(editor.choreography)[field]);
      return;
    }
    if (value === limitsOf(editor.choreography)[field]) return;
    editor.commit(next);
    const said = { spacing: `closer than ${value} m`, speed: `faster than ${value} m/s`, acceleration: `accelerating more than ${value} m/s²` };
    editor.say(`Warning of dancers ${said[field]}.`);
  }
  spacingLimit.addEventListener('change', () => setLimit(spacingLimit, 'spacing'));
  speedLimit.addEventListener('change', () => setLimit(speedLimit, 'speed'));
  accelerationLimit.addEventListener('change', () => setLimit(accelerationLimit, 'acceleration'));

  return { report: () => report, settled: () => answered };
}
