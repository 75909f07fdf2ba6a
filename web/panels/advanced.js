// SPDX-License-Identifier: MIT
// advanced.js: the "Advanced" panel: how the paths are computed (the motion of the paper, the
// kernel radius, the frames, the solver, and for the paper's Algorithm 1 the spread and its
// schedule) and the convergence plot of the paper's figure 6. The motions, solvers, schedules and
// limits are the core's (rules.js).
import { motionProblem, rules } from '../solver/rules.js';
import { controlMessage } from './messages.js';

// The motions in words; the core's name where a motion has none here.
const MOTION_LABELS = {
  samba: 'SAMBA: steadied (the paper’s method)',
  lisama: 'LISAMA: the first pass only',
  linear: 'Linear: straight lines, constant speed',
  dynamic: 'Dynamic: two dancers',
  spiral: 'Spiral: two dancers',
  sam: 'SAM: three dancers',
};

const SOLVER_LABELS = {
  steady: 'Steady: the converged solution (docs/solver.md)',
  paper: 'The paper’s Algorithm 1 (spread, schedule)',
};

const SOLVER_NOTES = {
  steady: 'Every dancer as steady as its neighbours allow, held near the first pass; the same result however the passes run.',
  paper: 'The passes as the paper writes them, stopped at its error threshold: small edits may swing the group.',
};

// The convergence plot: steadiness error per pass, log scale.
export function drawConvergence(canvas, history) {
  const { width, height } = canvas.getBoundingClientRect();
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.max(1, Math.round(width * ratio));
  canvas.height = Math.max(1, Math.round(height * ratio));
  const g = canvas.getContext('2d');
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, width, height);
  const values = Array.from(history ?? []).filter((value) => value > 0 && Number.isFinite(value));
  g.font = '11px system-ui, sans-serif';
  g.fillStyle = '#666';
  if (values.length === 0) {
    g.fillText('no passes run', 8, height / 2);
    return;
  }
  const logs = values.map(Math.log10);
  const low = Math.floor(Math.min(...logs));
  const high = Math.max(Math.ceil(Math.max(...logs)), low + 1);
  const left = 38;
  const bottom = height - 16;
  const x = (p) => left + ((width - left - 6) * p) / Math.max(values.length - 1, 1);
  const y = (log) => 6 + ((bottom - 6) * (high - log)) / (high - low);
  g.strokeStyle = '#e4e1d8';
  g.lineWidth = 1;
  for (let decade = low; decade <= high; ++decade) {
    g.beginPath();
    g.moveTo(left, y(decade));
    g.lineTo(width - 6, y(decade));
    g.stroke();
    g.fillText(`1e${decade}`, 2, y(decade) + 4);
  }
  g.fillText(`pass ${values.length}`, width - 60, height - 3);
  g.strokeStyle = '#d1495b';
  g.lineWidth = 1.5;
  g.beginPath();
  logs.forEach((log, p) => (p === 0 ? g.moveTo(x(p), y(log)) : g.lineTo(x(p), y(log))));
  g.stroke();
}

function readInteger(input, low, high) {
  const value = Math.round(Number(input.value));
  return input.value !== '' && Number.isFinite(value) ? Math.min(Math.max(value, low), high) : null;
}

// Also the whole-piece choice above the stage between the steadied paths and straight lines at
// constant speed (motion linear), to compare the two: back to steadied is the motion the piece had
// before (SAMBA's where it had none other). And Keep apart there (settings.apart, separation.h).
export function attachAdvanced(elements, editor) {
  const { motion, motionNote, radius, radiusLabel, frames, solver, solverNote, spread, schedule, convergence, stats, advanced, pathsSteadied, pathsStraight, keepApart } = elements;
  let steadiedMotion = rules().defaults.motion;
  const { motions, solvers, schedules, limits } = rules();
  for (const { name } of motions) motion.add(new Option(MOTION_LABELS[name] ?? name, name));
  for (const name of solvers) solver.add(new Option(SOLVER_LABELS[name] ?? name, name));
  for (const name of schedules) schedule.add(new Option(name, name));
  frames.max = String(limits.maxFrames);
  spread.max = String(limits.maxSpread);
  let history = null;
  let shown = null; // the settings and the motions' problems shown

  function render() {
    const { choreography } = editor;
    const n = choreography.start.length;
    const { settings } = choreography;
    const problems = motions.map(({ name }) => motionProblem(name, n));
    // Most changes (a dancer dragged, one added to a large group) change neither: the panel is left
    // alone then.
    if (shown && shown.settings === settings && shown.problems === problems.join('\n')) return;
    shown = { settings, problems: problems.join('\n') };
    [...motion.options].forEach((option, k) => {
      option.disabled = problems[k] !== '';
      option.title = problems[k];
    });
    motion.value = settings.motion;
    const unavailable = problems.filter(Boolean);
    motionNote.textContent = unavailable.length ? `Not for this group: ${unavailable.join('; ')}.` : '';
    if (document.activeElement !== radius) radius.value = String(settings.radius);
    radiusLabel.textContent = String(settings.radius);
    frames.value = String(settings.frames);
    solver.value = settings.solver;
    solverNote.textContent = SOLVER_NOTES[settings.solver] ?? '';
    // The spread and its schedule steer the paper's passes only.
    spread.disabled = schedule.disabled = settings.solver !== 'paper';
    spread.value = String(settings.spread);
    schedule.value = settings.schedule;
    if (settings.motion !== 'linear') steadiedMotion = settings.motion;
    pathsStraight.checked = settings.motion === 'linear';
    pathsSteadied.checked = !pathsStraight.checked;
    keepApart.checked = settings.apart;
    // Straight lines keep their own spacing: there is nothing to keep apart.
    keepApart.disabled = pathsStraight.checked;
  }
  editor.listen(({ choreography }) => {
    if (choreography) render();
  });
  render();

  motion.addEventListener('change', () => editor.changeSettings({ motion: motion.value }));
  pathsStraight.addEventListener('change', () => {
    editor.changeSettings({ motion: 'linear' });
    editor.say('Every dancer on straight lines at constant speed, as most formation tools move them: compare the warnings and the paths, then choose Steadied again.');
  });
  pathsSteadied.addEventListener('change', () => {
    editor.changeSettings({ motion: motionProblem(steadiedMotion, editor.dancerCount) ? rules().defaults.motion : steadiedMotion });
    editor.say('The steadied paths again.');
  });
  keepApart.addEventListener('change', () => {
    editor.changeSettings({ apart: keepApart.checked });
    editor.say(keepApart.checked
      ? 'Every pair kept at least as far apart as straight lines would keep them, up to the spacing limit.'
      : 'The steadied paths as they are, pairs that come close included.');
  });
  solver.addEventListener('change', () => editor.changeSettings({ solver: solver.value }));
  schedule.addEventListener('change', () => editor.changeSettings({ schedule: schedule.value }));
  // The radius is shown and computed while the slider moves, and made one undo step when let go.
  radius.addEventListener('input', () => editor.changeSettings({ radius: Number(radius.value) }, { gesture: true }));
  radius.addEventListener('change', () => editor.finishGesture());
  frames.addEventListener('change', () => {
    const value = readInteger(frames, 1, limits.maxFrames);
    if (value !== null) return editor.changeSettings({ frames: value });
    editor.warn(`${controlMessage('settings.frames: out of range')}: it stays at ${editor.choreography.settings.frames}.`);
    render();
  });
  spread.addEventListener('change', () => {
    const value = readInteger(spread, 1, limits.maxSpread);
    if (value !== null) return editor.changeSettings({ spread: value });
    editor.warn(`${controlMessage('settings.spread: out of range')}: it stays at ${editor.choreography.settings.spread}.`);
    render();
  });
  // The plot is drawn when the panel is open (a closed panel has no size).
  advanced.addEventListener('toggle', () => {
    if (advanced.open) drawConvergence(convergence, history);
  });
  new ResizeObserver(() => {
    if (advanced.open) drawConvergence(convergence, history);
  }).observe(convergence);

  return {
    showResult(result) {
      history = result.history;
      if (advanced.open) drawConvergence(convergence, history);
      const threads = result.threads > 1 ? ` on ${result.threads} threads` : '';
      stats.textContent = `${result.passes} passes · error ${result.error.toPrecision(3)} · ${result.milliseconds.toFixed(1)} ms${threads}`;
    },
  };
}
