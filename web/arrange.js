// arrange.js: formations made for the choreographer: a line, a circle or a block of dancers, a
// selection rearranged into one of them, a free place for a new dancer, and a new piece. Pure
// functions; places are in stage units (x right, y down) on the STAGE of state.js.
import { STAGE, engineNeutral, withDefaults } from './state.js';

export const ARRANGEMENTS = ['line', 'circle', 'block'];

// The usual distance between neighbours in a new arrangement, and the least one when a large
// group has to be squeezed onto the stage.
export const SPACING = 60;
const MIN_SPACING = 4;
const STAGE_MARGIN = 30;

// `count` places of an arrangement about `center`, neighbours `spacing` apart: a line from left to
// right; a circle clockwise from the top (one dancer: the centre); a block of rows of
// ceil(sqrt(count)) columns, left to right and front (top) to back, the last row centred.
export function arrangement(kind, count, center, spacing = SPACING) {
  const [cx, cy] = center;
  if (kind === 'line') return Array.from({ length: count }, (_, i) => [cx + (i - (count - 1) / 2) * spacing, cy]);
  if (kind === 'circle') {
    if (count === 1) return [[cx, cy]];
    // Neighbours on the circle are `spacing` apart along the chord.
    const radius = spacing / (2 * Math.sin(Math.PI / count));
    return Array.from({ length: count }, (_, i) => {
      const angle = -Math.PI / 2 + (2 * Math.PI * i) / count;
      return [engineNeutral(cx + radius * Math.cos(angle)), engineNeutral(cy + radius * Math.sin(angle))];
    });
  }
  if (kind === 'block') {
    const columns = Math.ceil(Math.sqrt(count));
    const rows = Math.ceil(count / columns);
    return Array.from({ length: count }, (_, i) => {
      const row = Math.floor(i / columns);
      const inRow = row === rows - 1 ? count - row * columns : columns;
      const column = i - row * columns;
      return [cx + (column - (inRow - 1) / 2) * spacing, cy + (row - (rows - 1) / 2) * spacing];
    });
  }
  throw new Error(`unknown arrangement ${kind}`);
}

function bounds(points) {
  const xs = points.map(([x]) => x);
  const ys = points.map(([, y]) => y);
  return { left: Math.min(...xs), right: Math.max(...xs), top: Math.min(...ys), bottom: Math.max(...ys) };
}

// The arrangement, its spacing reduced until it fits the stage (inside a margin) and its centre moved
// as little as it takes to be on the stage.
export function arrangementOnStage(kind, count, center, spacing = SPACING) {
  const room = [STAGE.width - 2 * STAGE_MARGIN, STAGE.height - 2 * STAGE_MARGIN];
  const unit = bounds(arrangement(kind, count, [0, 0], 1));
  const extent = [unit.right - unit.left, unit.bottom - unit.top];
  const fitted = Math.max(Math.min(spacing, ...extent.map((size, axis) => (size > 0 ? room[axis] / size : Infinity))), MIN_SPACING);
  const half = extent.map((size) => (size * fitted) / 2);
  const clamp = (value, axis) => Math.min(Math.max(value, STAGE_MARGIN + half[axis]), [STAGE.width, STAGE.height][axis] - STAGE_MARGIN - half[axis]);
  return arrangement(kind, count, [clamp(center[0], 0), clamp(center[1], 1)], fitted);
}

// New places for the dancers `indices` (whose current places are `points[i]`): the arrangement about
// their centroid, handed out in an order that keeps neighbours together (a line by x, a circle by
// angle about the centroid, a block by rows). Returns a Map from dancer index to place.
export function arrangeSelection(points, indices, kind) {
  const count = indices.length;
  const center = [0, 1].map((axis) => indices.reduce((sum, i) => sum + points[i][axis], 0) / count);
  const places = arrangementOnStage(kind, count, center);
  const angle = (i) => Math.atan2(points[i][1] - center[1], points[i][0] - center[0]);
  const order = [...indices];
  if (kind === 'line') order.sort((a, b) => points[a][0] - points[b][0] || points[a][1] - points[b][1] || a - b);
  // Clockwise from the top, as the circle's places run (y down: angles grow clockwise on screen).
  if (kind === 'circle') order.sort((a, b) => (angle(a) + 2.5 * Math.PI) % (2 * Math.PI) - (angle(b) + 2.5 * Math.PI) % (2 * Math.PI) || a - b);
  if (kind === 'block') order.sort((a, b) => points[a][1] - points[b][1] || points[a][0] - points[b][0] || a - b);
  return new Map(order.map((dancer, k) => [dancer, places[k]]));
}

// A place on the stage at least `spacing` from every occupied point, the nearest such to `near`
// (the stage's centre by default) on a grid of that spacing; where no grid place is that free, the
// freest one.
export function freeSpot(occupied, { near = [STAGE.width / 2, STAGE.height / 2], spacing = SPACING / 1.5 } = {}) {
  let best = null;
  for (let x = STAGE_MARGIN; x <= STAGE.width - STAGE_MARGIN; x += spacing) {
    for (let y = STAGE_MARGIN; y <= STAGE.height - STAGE_MARGIN; y += spacing) {
      // Squared distances in a plain loop: a hundred dancers in three formations, two hundred grid
      // places, at every added dancer.
      let nearest = Infinity;
      for (let k = 0; k < occupied.length; ++k) {
        const dx = occupied[k][0] - x;
        const dy = occupied[k][1] - y;
        nearest = Math.min(nearest, dx * dx + dy * dy);
      }
      const clearance = Math.sqrt(nearest);
      const free = clearance >= spacing;
      const distance = Math.hypot(x - near[0], y - near[1]);
      const better =
        !best ||
        (free && !best.free) ||
        (free === best.free && (free ? distance < best.distance : clearance > best.clearance));
      if (better) best = { place: [x, y], free, distance, clearance };
    }
  }
  return best.place;
}

// A new piece: `count` dancers (unnamed, holding no hands) from one arrangement to another, both
// centred on the stage.
export function newPiece({ count, start, end }) {
  const center = [STAGE.width / 2, STAGE.height / 2];
  return withDefaults({ start: arrangementOnStage(start, count, center), end: arrangementOnStage(end, count, center), links: [] });
}
