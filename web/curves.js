// curves.js: positions between frames. A dancer's frames are joined by a centripetal Catmull-Rom
// spline (alpha = 1/2), which neither overshoots nor forms cusps or loops inside a segment, so the
// drawn curve and the animated dancer follow the computed samples faithfully.

// Knot spacing floor: a dancer that stays in place has coincident samples, and a zero knot interval
// would divide by zero.
const MIN_KNOT_INTERVAL = 1e-6;

function knotInterval(p, q) {
  return Math.max(Math.sqrt(Math.hypot(q[0] - p[0], q[1] - p[1])), MIN_KNOT_INTERVAL);
}

function lerp(p, q, ta, tb, t) {
  const u = (t - ta) / (tb - ta);
  return [p[0] + (q[0] - p[0]) * u, p[1] + (q[1] - p[1]) * u];
}

// The point at s in [0, 1] between p1 and p2, with p0 and p3 their outer neighbours
// (Barry and Goldman's pyramidal form).
export function catmullRom(p0, p1, p2, p3, s) {
  const t1 = knotInterval(p0, p1);
  const t2 = t1 + knotInterval(p1, p2);
  const t3 = t2 + knotInterval(p2, p3);
  const t = t1 + (t2 - t1) * s;
  const a1 = lerp(p0, p1, 0, t1, t);
  const a2 = lerp(p1, p2, t1, t2, t);
  const a3 = lerp(p2, p3, t2, t3, t);
  const b1 = lerp(a1, a2, 0, t2, t);
  const b2 = lerp(a2, a3, t1, t3, t);
  return lerp(b1, b2, t1, t2, t);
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
  const last = frames.length / (2 * n) - 1;
  const point = (k) => [frames[2 * (k * n + i)], frames[2 * (k * n + i) + 1]];
  const reflect = (k, toward) => {
    const [p, q] = [point(k), point(toward)];
    return [2 * p[0] - q[0], 2 * p[1] - q[1]];
  };
  const clamped = Math.min(Math.max(t, 0), 1);
  let k;
  let s;
  if (times && times.length === last + 1) {
    k = segmentAt(times, clamped);
    s = (clamped - times[k]) / (times[k + 1] - times[k]);
  } else {
    const u = clamped * last;
    k = Math.min(Math.floor(u), last - 1);
    s = u - k;
  }
  if (s <= 0) return point(k);
  if (s >= 1) return point(k + 1);
  if (last === 1) return lerp(point(0), point(1), 0, 1, s);
  const p0 = k === 0 ? reflect(0, 1) : point(k - 1);
  const p3 = k + 1 === last ? reflect(last, last - 1) : point(k + 2);
  return catmullRom(p0, point(k), point(k + 1), p3, s);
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
// steps per frame draw a smooth curve at the default 30 frames and cost half of four.
export function sampleTrajectories(result, steps = 2) {
  const cached = sampled.get(result);
  if (cached && cached.steps === steps) return cached;
  const frameCount = result.frames.length / (2 * result.n);
  const times = sampleTimes(frameCount, result.times, steps);
  const points = Array.from({ length: result.n }, (_, i) => {
    const flat = new Float64Array(2 * times.length);
    times.forEach((time, s) => flat.set(positionAt(result.frames, result.n, i, time, result.times), 2 * s));
    return flat;
  });
  const samples = { steps, times, points };
  sampled.set(result, samples);
  return samples;
}
