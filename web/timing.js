// timing.js: the dance in counts and seconds (the file's `timing`, src/core/choreography.h): time t in
// [0, 1] is count 1 + t * counts, a count lasts 60 / tempo seconds. Counts are written in eights as
// dancers call them: "3-5" is count 5 of eight 3 (count 21). Pure functions of a choreography.
import { rules } from './rules.js';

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
