// SPDX-License-Identifier: MIT
// arrange.js: formations made for the choreographer: a line, a circle or a block of dancers, a
// selection rearranged into one of them, a free place for a new dancer, and a new piece. Pure
// functions; places are in file units (x right, y down), and arrangements are made on a real stage
// (the file's `stage`, stage-units.js): neighbours a usual distance apart in metres or feet, closer
// when the stage is too small for that, never closer than the spacing limit (the piece's
// `limits.spacing`): an arrangement that does not fit then is refused, saying so.
import { rules } from '../solver/rules.js';
import { engineNeutral, withDefaults } from './state.js';

export const ARRANGEMENTS = ['line', 'circle', 'block'];

const METRES_PER_FOOT = 0.3048;
// The stage the core's default radius is set for: 50 file units a metre (src/core/model/stage.h).
const DEFAULT_UNITS_PER_METRE = 50;
// The usual distance between neighbours of a new arrangement: 1.2 m (an arm's length between two
// dancers), on a football field two marching steps of 22.5 inches; never under 1.5 spacing limits.
const USUAL_METRES = 1.2;
const FIELD_INTERVAL_FEET = 3.75;

// File units to the metre on a stage.
export const unitsPerMetre = (stage) => stage.scale / (stage.unit === 'ft' ? METRES_PER_FOOT : 1);

const onField = (stage) => stage.unit === 'ft' && stage.width === 360 && stage.depth === 160;

// The distances an arrangement on `stage` keeps between neighbours (file units): the usual one, and
// the least (the spacing limit, metres).
export function spacingsFor(stage, spacingLimit) {
  const perMetre = unitsPerMetre(stage);
  const usualMetres = onField(stage) ? FIELD_INTERVAL_FEET * METRES_PER_FOOT : USUAL_METRES;
  return { usual: Math.max(usualMetres, 1.5 * spacingLimit) * perMetre, least: spacingLimit * perMetre };
}

// `count` places of an arrangement about `center`, neighbours `spacing` apart: a line from left to
// right; a circle clockwise from the top (one dancer: the centre); a block of rows of
// ceil(sqrt(count)) columns, left to right and front (top) to back, the last row centred.
export function arrangement(kind, count, center, spacing) {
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
  let left = Infinity;
  let right = -Infinity;
  let top = Infinity;
  let bottom = -Infinity;
  for (const [x, y] of points) {
    left = Math.min(left, x);
    right = Math.max(right, x);
    top = Math.min(top, y);
    bottom = Math.max(bottom, y);
  }
  return { left, right, top, bottom };
}

const stageBox = ({ width, depth, scale, corner }) => ({ left: corner[0], top: corner[1], right: corner[0] + width * scale, bottom: corner[1] + depth * scale });

const rounded = (x) => Number(x.toPrecision(3));
const inUnit = (stage, fileUnits) => `${rounded(fileUnits / stage.scale)} ${stage.unit}`;

// The arrangement on the stage, neighbours as far apart as the usual spacing or as the stage
// allows (the outer dancers a quarter of a spacing inside its edges), about `center` moved as
// little as it takes to be on the stage. Returns {places, spacing} (spacing in file units), or
// {problem} when even the least spacing does not fit.
export function arrangementOnStage(kind, count, center, stage, spacingLimit) {
  const { usual, least } = spacingsFor(stage, spacingLimit);
  const box = stageBox(stage);
  const room = [box.right - box.left, box.bottom - box.top];
  const unit = bounds(arrangement(kind, count, [0, 0], 1));
  // The room an arrangement of spacing 1 takes: its extent and half a spacing. (A whole spacing, a
  // half at each edge, would put 16 in a line on a 12 m stage exactly 0.75 m apart: as close as the
  // limit, and a rounding error from being warned of.)
  const footprint = [unit.right - unit.left + 0.5, unit.bottom - unit.top + 0.5];
  const fits = Math.min(...footprint.map((size, axis) => room[axis] / size));
  const spacing = Math.min(usual, fits);
  if (spacing < least * (1 - 1e-12)) {
    const axis = footprint[0] * least / room[0] >= footprint[1] * least / room[1] ? 0 : 1;
    const needed = footprint[axis] * least;
    return { problem: `a ${kind} of ${count} dancers at least ${inUnit(stage, least)} apart (the spacing limit) takes ${inUnit(stage, needed)} ${axis === 0 ? 'across' : 'from front to back'}, and the stage is ${inUnit(stage, room[axis])} ${axis === 0 ? 'wide' : 'deep'}` };
  }
  const half = footprint.map((size) => ((size - 0.5) * spacing) / 2);
  const margin = spacing / 4;
  const clamp = (value, axis) => {
    const low = [box.left, box.top][axis] + margin + half[axis];
    const high = [box.right, box.bottom][axis] - margin - half[axis];
    return Math.min(Math.max(value, low), high);
  };
  return { places: arrangement(kind, count, [clamp(center[0], 0), clamp(center[1], 1)], spacing), spacing };
}

// New places for the dancers `indices` (whose current places are `points[i]`): the arrangement on
// the stage about their centroid (arrangementOnStage), handed out in an order that keeps neighbours
// together (a line by x, a circle by angle about the centroid, a block by rows). Returns {places: a
// Map from dancer index to place, spacing}, or {problem}.
export function arrangeSelection(points, indices, kind, stage, spacingLimit) {
  const count = indices.length;
  const center = [0, 1].map((axis) => indices.reduce((sum, i) => sum + points[i][axis], 0) / count);
  const arranged = arrangementOnStage(kind, count, center, stage, spacingLimit);
  if (arranged.problem) return arranged;
  const angle = (i) => Math.atan2(points[i][1] - center[1], points[i][0] - center[0]);
  const order = [...indices];
  if (kind === 'line') order.sort((a, b) => points[a][0] - points[b][0] || points[a][1] - points[b][1] || a - b);
  // Clockwise from the top, as the circle's places run (y down: angles grow clockwise on screen).
  if (kind === 'circle') order.sort((a, b) => (angle(a) + 2.5 * Math.PI) % (2 * Math.PI) - (angle(b) + 2.5 * Math.PI) % (2 * Math.PI) || a - b);
  if (kind === 'block') order.sort((a, b) => points[a][1] - points[b][1] || points[a][0] - points[b][0] || a - b);
  return { places: new Map(order.map((dancer, k) => [dancer, arranged.places[k]])), spacing: arranged.spacing };
}

// A place on the stage (a box {left, top, right, bottom}, file units) at least `spacing` from every
// occupied point, the nearest such to its centre on a grid of that spacing inside half a spacing
// of its edges; where no grid place is that free, the freest one.
export function freeSpot(occupied, box, spacing) {
  const near = [(box.left + box.right) / 2, (box.top + box.bottom) / 2];
  // The grid is centred on the stage, so that the centre itself is one of its places.
  const columns = Math.max(0, Math.floor((box.right - box.left - spacing) / (2 * spacing)));
  const rows = Math.max(0, Math.floor((box.bottom - box.top - spacing) / (2 * spacing)));
  let best = null;
  for (let column = -columns; column <= columns; ++column) {
    for (let row = -rows; row <= rows; ++row) {
      const x = near[0] + column * spacing;
      const y = near[1] + row * spacing;
      // Squared distances in a plain loop: a hundred dancers in three formations, hundreds of grid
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

// A new piece on `stage`: `count` dancers (unnamed, holding no hands) from one arrangement to
// another, both centred on the stage, with the timing and limits given. Returns {choreography,
// spacing} or {problem} (arrangementOnStage's). Who goes where at the end is the caller's (assign.js).
export function newPiece({ count, start, end, title = '', stage, timing, limits }) {
  const box = stageBox(stage);
  const center = [(box.left + box.right) / 2, (box.top + box.bottom) / 2];
  const spacingLimit = limits.spacing;
  const from = arrangementOnStage(start, count, center, stage, spacingLimit);
  if (from.problem) return from;
  const to = arrangementOnStage(end, count, center, stage, spacingLimit);
  if (to.problem) return to;
  // The solver's neighbourhood as large in metres as its default on the stage it was set for (150
  // file units at 50 to the metre: 3 m), not in file units (150 units of a football field are 60 ft).
  const radius = (rules().defaults.radius / DEFAULT_UNITS_PER_METRE) * unitsPerMetre(stage);
  return {
    choreography: withDefaults({ title, start: from.places, end: to.places, links: [], settings: { radius }, stage, ...(timing ? { timing } : {}), limits }),
    spacing: Math.min(from.spacing, to.spacing),
  };
}
