// hit-test.js: what a press on the stage is on. Marks come first: those of the formation being edited,
// then pins, then the marks of the other formations, and a press near a mark (within twice its reach)
// takes the mark even when a path runs closer, so grabbing a dancer never pins its path by accident;
// only then the dancers drawn at the time shown and the paths. Pure: the view transform and the
// computed result are given.
//
// hitTest(scene, canvasPoint, pointerType) -> null or one of
//   {kind: 'mark', formation, dancer}          a dancer's place in a formation ('start', 'end', k)
//   {kind: 'pin', pin, dancer}
//   {kind: 'figure', dancer, t, at}            a dancer drawn at the time shown, between formations
//   {kind: 'trajectory', dancer, t, at}        a point of a drawn path, t strictly inside (0, 1)
// scene: {choreography, result (flat, or null), view (view.js), formation, time}
import { positionAt, sampleTrajectories } from './curves.js';
import { formationsInOrder, placesOf } from './state.js';

export const PIN_RADIUS = 7; // CSS pixels

// The radius of a mark in CSS pixels: 11 at full size, smaller when the view is zoomed out far (a
// phone shows the stage at less than half size) so that neighbours' marks do not cover each other.
export function markRadius(scale) {
  return Math.min(Math.max(12 * scale, 7), 11);
}

// How far outside a mark a press still takes it: a finger is less precise than a mouse.
export function slop(pointerType) {
  return pointerType === 'touch' ? 12 : 4;
}

// The point of segment a-b closest to p, as [squared distance, fraction along the segment].
function closestOnSegment([px, py], [ax, ay], [bx, by]) {
  const [dx, dy] = [bx - ax, by - ay];
  const lengthSquared = dx * dx + dy * dy;
  const u = lengthSquared > 0 ? Math.min(Math.max(((px - ax) * dx + (py - ay) * dy) / lengthSquared, 0), 1) : 0;
  const [qx, qy] = [ax + dx * u - px, ay + dy * u - py];
  return [qx * qx + qy * qy, u];
}

// The point of a drawn path nearest the canvas point within reach (CSS pixels), or null.
export function nearestOnTrajectory(result, view, canvasPoint, reach) {
  const { times, points } = sampleTrajectories(result);
  let best = null;
  let bestSquared = reach * reach;
  for (let i = points.length - 1; i >= 0; --i) {
    const flat = points[i];
    let previous = view.toCanvas([flat[0], flat[1]]);
    for (let s = 1; s < times.length; ++s) {
      const here = view.toCanvas([flat[2 * s], flat[2 * s + 1]]);
      const [squared, u] = closestOnSegment(canvasPoint, previous, here);
      if (squared < bestSquared) {
        bestSquared = squared;
        best = { dancer: i, t: times[s - 1] + (times[s] - times[s - 1]) * u };
      }
      previous = here;
    }
  }
  if (!best || !(best.t > 0 && best.t < 1)) return null;
  return { ...best, at: positionAt(result.frames, result.n, best.dancer, best.t, result.times) };
}

export function hitTest({ choreography, result, view, formation, time }, point, pointerType) {
  const radius = markRadius(view.scale);
  const reach = radius + slop(pointerType);
  const n = choreography.start.length;
  const usable = result && result.n === n;
  let best = null;
  let bestDistance = Infinity;
  const consider = (place, hit, within) => {
    const [x, y] = view.toCanvas(place);
    const distance = Math.hypot(point[0] - x, point[1] - y);
    if (distance <= within && distance < bestDistance) {
      best = hit;
      bestDistance = distance;
    }
  };
  const others = formationsInOrder(choreography).filter((f) => f !== formation);
  const marksOf = (f, within) => placesOf(choreography, f).forEach((place, dancer) => consider(place, { kind: 'mark', formation: f, dancer }, within));
  for (const within of [reach, 2 * reach]) {
    if (formation !== null) marksOf(formation, within);
    if (best) return best;
    if (within === reach) {
      choreography.pins.forEach((pin, p) => consider(pin.at, { kind: 'pin', pin: p, dancer: pin.dancer }, PIN_RADIUS + slop(pointerType)));
      if (best) return best;
    }
    // The end, then the start, then the key formations: the order they are drawn in, top first.
    for (const f of ['end', 'start', ...others.filter(Number.isInteger)]) if (others.includes(f)) marksOf(f, within);
    if (best) return best;
  }
  if (!usable) return null;
  if (formation === null) {
    for (let dancer = 0; dancer < n; ++dancer) {
      const at = positionAt(result.frames, n, dancer, time, result.times);
      consider(at, { kind: 'figure', dancer, t: time, at }, reach);
    }
    if (best) return best;
  }
  const trajectory = nearestOnTrajectory(result, view, point, reach - radius + 6);
  return trajectory ? { kind: 'trajectory', ...trajectory } : null;
}
