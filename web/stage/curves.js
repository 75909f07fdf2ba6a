// SPDX-License-Identifier: MIT
// curves.js: positions between frames. A dancer's frames are joined by a centripetal Catmull-Rom
// spline (alpha = 1/2), which neither overshoots nor forms cusps or loops inside a segment, so the
// drawn curve and the animated dancer follow the computed samples faithfully.

// Knot spacing floor: a dancer that stays in place has coincident samples, and a zero knot interval
// would divide by zero.
const MIN_KNOT_INTERVAL = 1e-6;

// Plain numbers throughout, no array per point: a crowd's paths are hundreds of thousands of them.
function knotInterval(px, py, qx, qy) {
  return Math.max(Math.sqrt(Math.hypot(qx - px, qy - py)), MIN_KNOT_INTERVAL);
}

function lerp(a, b, ta, tb, t) {
  return a + (b - a) * ((t - ta) / (tb - ta));
}

// The point at s in [0, 1] between p1 and p2, with p0 and p3 their outer neighbours
// (Barry and Goldman's pyramidal form), written into out[at], out[at + 1].
function catmullRomInto(p0x, p0y, p1x, p1y, p2x, p2y, p3x, p3y, s, out, at) {
  const t1 = knotInterval(p0x, p0y, p1x, p1y);
  const t2 = t1 + knotInterval(p1x, p1y, p2x, p2y);
  const t3 = t2 + knotInterval(p2x, p2y, p3x, p3y);
  const t = t1 + (t2 - t1) * s;
  const a1x = lerp(p0x, p1x, 0, t1, t);
  const a1y = lerp(p0y, p1y, 0, t1, t);
  const a2x = lerp(p1x, p2x, t1, t2, t);
  const a2y = lerp(p1y, p2y, t1, t2, t);
  const a3x = lerp(p2x, p3x, t2, t3, t);
  const a3y = lerp(p2y, p3y, t2, t3, t);
  const b1x = lerp(a1x, a2x, 0, t2, t);
  const b1y = lerp(a1y, a2y, 0, t2, t);
  const b2x = lerp(a2x, a3x, t1, t3, t);
  const b2y = lerp(a2y, a3y, t1, t3, t);
  out[at] = lerp(b1x, b2x, t1, t2, t);
  out[at + 1] = lerp(b1y, b2y, t1, t2, t);
}

export function catmullRom(p0, p1, p2, p3, s) {
  const out = [0, 0];
  catmullRomInto(...p0, ...p1, ...p2, ...p3, s, out, 0);
  return out;
}

// The time of each frame: `times` when the solver gives them (it inserts frames at the times of pins
// and key formations, so frames are not evenly spaced then), else frame k of f + 2 at k / (f + 1).
export function frameTimes(frameCount, times = null) {
  if (times && times.length === frameCount) return times;
  return Float64Array.from({ length: frameCount }, (_, k) => k / (frameCount - 1));
}

// The segment holding time t: the largest k < last with times[k] <= t (binary search).
function segmentAt(times, t) {
  let low = 0;
  let high = times.length - 2;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (times[middle] <= t) low = middle;
    else high = middle - 1;
  }
  return low;
}

// Dancer i's position at time t in [0, 1] from flat frames ((f + 2) formations of n (x, y) pairs),
// with frame k at times[k] (see frameTimes) when `times` is given. The knot at frame k has time
// times[k], so the curve passes through each frame exactly at its time (a pin or key formation
// between evenly spaced frames is met at its own time). Past the first and last frames the curve
// continues by reflection, so it ends with the speed the samples have there.
export function positionAt(frames, n, i, t, times = null) {
  const out = [0, 0];
  positionInto(frames, n, i, t, times, out, 0);
  return out;
}

// Every dancer's position at time t, as positionAt gives each (the same numbers), into out: a
// Float64Array of n (x, y) pairs. For a crowd in motion: the segment is found once, and no array is
// made per dancer.
export function positionsAt(frames, n, t, times = null, out = new Float64Array(2 * n)) {
  const [k, s] = segmentOf(frames.length / (2 * n) - 1, t, times);
  for (let i = 0; i < n; ++i) positionInSegment(frames, n, i, k, s, out, 2 * i);
  return out;
}

// The segment k (between frames k and k + 1) holding time t, and the fraction s of it at t.
function segmentOf(last, t, times) {
  const clamped = Math.min(Math.max(t, 0), 1);
  if (times && times.length === last + 1) {
    const k = segmentAt(times, clamped);
    return [k, (clamped - times[k]) / (times[k + 1] - times[k])];
  }
  const u = clamped * last;
  const k = Math.min(Math.floor(u), last - 1);
  return [k, u - k];
}

// positionAt written into out[at], out[at + 1].
function positionInto(frames, n, i, t, times, out, at) {
  const [k, s] = segmentOf(frames.length / (2 * n) - 1, t, times);
  positionInSegment(frames, n, i, k, s, out, at);
}

// Dancer i's position at fraction s of segment k, into out[at], out[at + 1]. Frame f's x is at
// frames[2 * i + f * stride] (indices written out, no function made per call: thousands of calls a
// drawing in playback).
function positionInSegment(frames, n, i, k, s, out, at) {
  const stride = 2 * n;
  const last = frames.length / stride - 1;
  const x = 2 * i;
  const y = x + 1;
  if (s <= 0 || s >= 1) {
    const frame = (s <= 0 ? k : k + 1) * stride;
    out[at] = frames[x + frame];
    out[at + 1] = frames[y + frame];
    return;
  }
  if (last === 1) {
    out[at] = lerp(frames[x], frames[x + stride], 0, 1, s);
    out[at + 1] = lerp(frames[y], frames[y + stride], 0, 1, s);
    return;
  }
  const f1 = k * stride; // frames k and k + 1, and their outer neighbours
  const f2 = f1 + stride;
  const end = last * stride;
  // Past the ends, the reflection of the neighbouring frame.
  const p0x = k === 0 ? 2 * frames[x] - frames[x + stride] : frames[x + f1 - stride];
  const p0y = k === 0 ? 2 * frames[y] - frames[y + stride] : frames[y + f1 - stride];
  const p3x = f2 === end ? 2 * frames[x + end] - frames[x + end - stride] : frames[x + f2 + stride];
  const p3y = f2 === end ? 2 * frames[y + end] - frames[y + end - stride] : frames[y + f2 + stride];
  catmullRomInto(p0x, p0y, frames[x + f1], frames[y + f1], frames[x + f2], frames[y + f2], p3x, p3y, s, out, at);
}

// The times at which a trajectory is drawn (and hit-tested): every frame's time and `steps` - 1
// evenly spaced times inside each segment, so the drawn polyline passes through every frame.
export function sampleTimes(frameCount, times = null, steps = 4) {
  const knots = frameTimes(frameCount, times);
  const out = [knots[0]];
  for (let k = 0; k + 1 < knots.length; ++k) {
    for (let s = 1; s < steps; ++s) out.push(knots[k] + ((knots[k + 1] - knots[k]) * s) / steps);
    out.push(knots[k + 1]);
  }
  return out;
}

const sampled = new WeakMap();

// Each dancer's path at the times of sampleTimes, in stage units: {times, points: one Float64Array
// of (x, y) pairs per dancer}. Computed once per result (results are never changed once made). Two
// steps per frame draw a smooth curve at the default 30 frames and cost half of four; a crowd's
// paths (more than CROWD_DANCERS dancers, drawn one pixel wide as a texture) take one, the frames.
export const CROWD_DANCERS = 300;

export function sampleTrajectories(result, steps = result.n > CROWD_DANCERS ? 1 : 2) {
  const cached = sampled.get(result);
  if (cached && cached.steps === steps) return cached;
  const { frames, n } = result;
  const frameCount = frames.length / (2 * n);
  const times = sampleTimes(frameCount, result.times, steps);
  // One step a segment samples the frames themselves: copied (a thousand dancers' paths are
  // sampled on every result of a drag).
  const sample =
    steps === 1
      ? (i, flat) => {
          for (let k = 0; k < frameCount; ++k) {
            flat[2 * k] = frames[2 * (k * n + i)];
            flat[2 * k + 1] = frames[2 * (k * n + i) + 1];
          }
        }
      : (i, flat) => times.forEach((time, s) => positionInto(frames, n, i, time, result.times, flat, 2 * s));
  // One buffer for all the paths, each dancer's a view of it: a buffer each cost the browser
  // microseconds apiece.
  const all = new Float64Array(2 * times.length * n);
  const points = Array.from({ length: n }, (_, i) => {
    const flat = all.subarray(2 * times.length * i, 2 * times.length * (i + 1));
    sample(i, flat);
    return flat;
  });
  const samples = { steps, times, points };
  sampled.set(result, samples);
  return samples;
}
