// warnings.js: the spacing and speed warnings of the dance drawn (the core's checks, src/core/checks.h,
// the same as `samba-choreo check` gives): every pair closer than the spacing limit at its closest,
// every dancer faster than the speed limit at its fastest, listed with the dancers and the time;
// clicking one shows that time and selects those dancers, and marks the place on the stage (a red
// ring of the limit's size, dashed for a speed). Each is marked on the timeline (a red tick). The
// limits are the piece's (`limits`, metres and metres per second), set here; the core checks a limit
// typed in. On a stage in feet (a football field) a speed is also given as drill software gives it:
// "N to 5", steps a count to five yards.
import { positionAt } from './curves.js';
import { dancerName } from './dancers.js';
import { rules } from './rules.js';
import { SambaError } from './samba.js';
import { timeLabel } from './timing.js';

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

// The words of a warning, as text (names are the user's and reach the page only as text).
export function describeWarning(choreography, warning) {
  if (warning.dancers) {
    const [a, b] = warning.dancers;
    return `${dancerName(choreography, a)} and ${dancerName(choreography, b)}: ${warning.distance.toFixed(2)} m apart at ${timeLabel(choreography, warning.t)}`;
  }
  const middle = (warning.t[0] + warning.t[1]) / 2;
  const toFive = toFiveOn(choreography, warning.perCount);
  const figures = `${warning.speed.toFixed(2)} m/s (${warning.perCount.toFixed(2)} m a count${toFive ? `, ${toFive}` : ''})`;
  return `${dancerName(choreography, warning.dancer)}: ${figures} at ${timeLabel(choreography, middle)}`;
}

// The fastest speed of all: "2.29 m/s", on a field "2.29 m/s, 4 to 5".
export function fastestWords(choreography, { speed, perCount }) {
  const toFive = toFiveOn(choreography, perCount);
  return `${speed.toFixed(2)} m/s${toFive ? `, ${toFive}` : ''}`;
}

// The time a warning is about: the closest approach, or the middle of the fastest step.
export const warningTime = (warning) => (warning.dancers ? warning.t : (warning.t[0] + warning.t[1]) / 2);

export const warningDancers = (warning) => warning.dancers ?? [warning.dancer];

// core: the page's own module (samba.js's Solver), for limits typed in; reader: the worker that
// checks (validator-client.js).
export function attachWarnings(elements, editor, stage, core, reader) {
  const { warningList, warningSummary, spacingLimit, speedLimit, keyframes: track } = elements;
  let checked = { result: null, choreography: null };
  let report = null; // the core's checks of the result drawn, its lists cut to MOST_LISTED each
  let totals = null; // {spacing, speed}: how many warnings of each the checks found
  let chosen = null; // the warning last clicked (one of report's)

  // The warnings listed: the first MOST_LISTED of each kind.
  const listed = () => (report ? [...report.spacing, ...report.speed] : []);

  function showLimits() {
    const limits = limitsOf(editor.choreography);
    if (document.activeElement !== spacingLimit) spacingLimit.value = String(limits.spacing);
    if (document.activeElement !== speedLimit) speedLimit.value = String(limits.speed);
  }

  function renderList() {
    const { choreography } = editor;
    const list = listed();
    const total = totals ? totals.spacing + totals.speed : 0;
    warningSummary.textContent = !report
      ? 'Checked once the paths are computed.'
      : total === 0
        ? `No pair closer than ${limitsOf(choreography).spacing} m, nobody faster than ${limitsOf(choreography).speed} m/s (fastest: ${fastestWords(choreography, report.fastest)}).`
        : `${totals.spacing} too close, ${totals.speed} too fast.`;
    if (list.length < total) warningSummary.textContent += ` The first ${MOST_LISTED} of each are listed.`;
    warningList.replaceChildren(
      ...list.map((warning) => {
        const item = document.createElement('li');
        const button = document.createElement('button');
        button.type = 'button';
        button.className = warning.dancers ? 'warning spacing' : 'warning speed';
        button.textContent = describeWarning(choreography, warning);
        button.addEventListener('click', () => {
          chosen = warning;
          editor.setTime(warningTime(warning));
          editor.select(warningDancers(warning));
          stage.requestDraw();
        });
        item.append(button);
        return item;
      }),
    );
    track.querySelectorAll('.warning-mark').forEach((mark) => mark.remove());
    list.forEach((warning) => {
      const mark = document.createElement('div');
      mark.className = 'warning-mark';
      mark.style.left = `${warningTime(warning) * 100}%`;
      mark.title = describeWarning(choreography, warning);
      track.append(mark);
    });
  }

  // Checks the result drawn when it or the piece changed since the last check, in the reader's
  // worker (a crowd's checks take seconds): one check at a time, then the newest one asked for.
  // Not during a gesture (a drag): its checks would be stale before they came, and would take a
  // processor core from the drawing and the solver all along; the piece it ends on is checked.
  let checking = false;
  let answered = Promise.resolve(); // settles once the newest result drawn is checked and listed
  function check() {
    const result = stage.usableResult;
    const { choreography } = editor;
    if (editor.history.previewing) return;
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
        renderList();
        stage.requestDraw();
        return;
      }
    } finally {
      checking = false;
    }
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
    const dancers = warningDancers(warning);
    const t = warningTime(warning);
    const places = dancers.map((i) => positionAt(result.frames, result.n, i, t, result.times));
    const centre = [places.reduce((sum, p) => sum + p[0], 0) / places.length, places.reduce((sum, p) => sum + p[1], 0) / places.length];
    const [x, y] = view.toCanvas(centre);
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
      editor.warn(`${error.message}. The limit stays at ${limitsOf(editor.choreography)[field]}.`);
      input.value = String(limitsOf(editor.choreography)[field]);
      return;
    }
    if (value === limitsOf(editor.choreography)[field]) return;
    editor.commit(next);
    editor.say(field === 'spacing' ? `Warning of dancers closer than ${value} m.` : `Warning of dancers faster than ${value} m/s.`);
  }
  spacingLimit.addEventListener('change', () => setLimit(spacingLimit, 'spacing'));
  speedLimit.addEventListener('change', () => setLimit(speedLimit, 'speed'));

  return { report: () => report, settled: () => answered };
}
