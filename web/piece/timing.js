// SPDX-License-Identifier: MIT
// timing.js: the dance in counts and seconds (the file's `timing`, src/core/model/choreography.h):
// time t in [0, 1] is count 1 + t * counts, a count lasts 60 / tempo seconds. Counts are written in
// eights as dancers call them: "3-5" is count 5 of eight 3 (count 21). Pure functions of a
// choreography.
import { composing } from '../panels/keyboard.js';
import { controlMessage } from '../panels/messages.js';
import { setText } from '../panels/page-writes.js';
import { rules } from '../solver/rules.js';

// The piece's timing, the core's defaults for a piece that has none.
export function timingOf(choreography) {
  return { ...rules().defaultTiming, ...choreography.timing };
}

export const secondsPerCount = (timing) => 60 / timing.tempo;

export const durationSeconds = (timing) => timing.counts * secondsPerCount(timing);

export const countAt = (timing, t) => 1 + t * timing.counts;

export const secondsAt = (timing, t) => t * durationSeconds(timing);

// The count under way at a (real) count: "eight-count" of the whole count reached, 1-based.
export function countLabel(count) {
  const whole = Math.max(Math.floor(count + 1e-9), 1);
  return `${Math.floor((whole - 1) / 8) + 1}-${((whole - 1) % 8) + 1}`;
}

export function secondsLabel(seconds) {
  const minutes = Math.floor(seconds / 60);
  const rest = seconds - 60 * minutes;
  return minutes > 0 ? `${minutes}:${rest.toFixed(1).padStart(4, '0')}` : `${seconds.toFixed(1)} s`;
}

// Where time t is, in counts and seconds: "3-5 · 10.0 s".
export function timeLabel(choreography, t) {
  const timing = timingOf(choreography);
  return `${countLabel(countAt(timing, t))} · ${secondsLabel(secondsAt(timing, t))}`;
}

// "9" (count 9) or "2-1" (eight 2, count 1, also count 9) as a count, or null.
export function parseCount(text) {
  const match = /^\s*(\d{1,6})(?:\s*-\s*([1-8]))?\s*$/u.exec(text);
  if (!match) return null;
  return match[2] === undefined ? Number(match[1]) : (Number(match[1]) - 1) * 8 + Number(match[2]);
}

// The time of a count: (count - 1) / counts.
export const timeOfCount = (timing, count) => (count - 1) / timing.counts;

// The timeline in counts: the count shown (and its second), the tempo and length in counts, a box to
// go to a count, marks at each eight on the track, snapping of key formations to counts, playback
// at the tempo (the duration it gives playback.js). A tempo or length typed in is checked by the core.
export function attachTiming(elements, editor, validator) {
  const { countLabel: label, tempo, counts, goCount, snapCounts, keyframes: track } = elements;
  const { minTempo, maxTempo, maxCounts } = rules().limits;
  tempo.min = String(minTempo);
  tempo.max = String(maxTempo);
  counts.max = String(maxCounts);

  function render() {
    const { choreography } = editor;
    const timing = timingOf(choreography);
    setText(label, timeLabel(choreography, editor.time));
    if (document.activeElement !== tempo) tempo.value = String(timing.tempo);
    if (document.activeElement !== counts) counts.value = String(timing.counts);
  }

  let marked = null;
  function markEights() {
    const timing = timingOf(editor.choreography);
    if (marked === timing.counts) return;
    marked = timing.counts;
    track.querySelectorAll('.eight-mark').forEach((mark) => mark.remove());
    const eights = Math.ceil(timing.counts / 8);
    if (eights > 200) return;
    for (let eight = 1; eight <= eights; ++eight) {
      const mark = document.createElement('div');
      mark.className = 'eight-mark';
      mark.style.left = `${(timeOfCount(timing, 8 * (eight - 1) + 1)) * 100}%`;
      mark.textContent = String(eight);
      track.prepend(mark);
    }
  }

  editor.listen((changes) => {
    if (changes.time || changes.choreography) render();
    if (changes.choreography) markEights();
  });
  render();
  markEights();

  const snapToCount = (t) => {
    const { counts: length } = timingOf(editor.choreography);
    return Math.round(t * length) / length;
  };
  const gridTime = editor.snapTime;
  snapCounts.addEventListener('change', () => {
    editor.snapTime = snapCounts.checked ? snapToCount : gridTime;
  });

  // A timing field typed in: the piece with it, checked by the core; a bad value is put back.
  function setTiming(input, field) {
    const value = input.value.trim() === '' ? 'nothing' : Number(input.value);
    const before = timingOf(editor.choreography);
    const next = { ...editor.choreography, timing: { ...before, [field]: value } };
    try {
      validator.validate(JSON.stringify(next));
    } catch (error) {
      editor.warn(`${controlMessage(error.message)}: it stays at ${before[field]}.`);
      input.value = String(before[field]);
      return;
    }
    if (value === before[field]) return;
    editor.commit(next);
    const timing = timingOf(next);
    editor.say(`${timing.counts} counts at ${timing.tempo} beats per minute: the piece lasts ${secondsLabel(durationSeconds(timing))}.`);
  }
  tempo.addEventListener('change', () => setTiming(tempo, 'tempo'));
  counts.addEventListener('change', () => setTiming(counts, 'counts'));

  goCount.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter' || composing(event)) return;
    event.preventDefault();
    const timing = timingOf(editor.choreography);
    const count = parseCount(goCount.value);
    if (count === null || count < 1 || count > timing.counts + 1) {
      const last = countLabel(timing.counts);
      const end = countLabel(timing.counts + 1);
      editor.warn(`“${goCount.value.slice(0, 20)}” is not a count of this piece: its ${timing.counts} ${timing.counts === 1 ? 'count is' : 'counts are'} 1 to ${timing.counts} (1-1 to ${last}) and it ends on count ${timing.counts + 1} (${end}).`);
      return;
    }
    editor.setTime(timeOfCount(timing, count));
  });

  return { duration: () => durationSeconds(timingOf(editor.choreography)) * 1000 };
}
