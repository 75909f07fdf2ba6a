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

// Dancer i's position at time t in [0, 1] from flat frames ((f + 2) formations of n (x, y) pairs).
// Past the first and last frames the curve continues by reflection, so it ends with the speed the
// samples have there.
export function positionAt(frames, n, i, t) {
  const last = frames.length / (2 * n) - 1;
  const point = (k) => [frames[2 * (k * n + i)], frames[2 * (k * n + i) + 1]];
  const reflect = (k, toward) => {
    const [p, q] = [point(k), point(toward)];
    return [2 * p[0] - q[0], 2 * p[1] - q[1]];
  };
  const u = Math.min(Math.max(t, 0), 1) * last;
  const k = Math.min(Math.floor(u), last - 1);
  const s = u - k;
  if (s === 0) return point(k);
  if (s === 1) return point(k + 1);
  if (last === 1) return lerp(point(0), point(1), 0, 1, s);
  const p0 = k === 0 ? reflect(0, 1) : point(k - 1);
  const p3 = k + 1 === last ? reflect(last, last - 1) : point(k + 2);
  return catmullRom(p0, point(k), point(k + 1), p3, s);
}
