// SPDX-License-Identifier: MIT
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
//
// At 10,000 dancers a press must not weigh every mark and every piece of every path: a uniform grid
// (BoxGrid) of the places of each formation, of the dancers at the time shown and of the paths'
// segments, made once for each (they are never changed once made), gives the few near the press.
// They are then weighed in the order a search of all of them would take, with the same arithmetic,
// so the answer is the one of that search (tests/unit/hit-test.test.mjs compares them).
import { formationsInOrder, placesOf } from '../piece/state.js';
import { positionAt, sampleTrajectories } from './curves.js';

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

// A uniform grid over m boxes (stage units; boxes[4k..4k+3] = x0, y0, x1, y1 of box k), each box
// listed in every cell it overlaps (cells in compressed rows). A cell holds about two boxes' worth of
// area and is at least as wide as the boxes are on average, so a box lies in a few cells.
export class BoxGrid {
  constructor(boxes) {
    const m = boxes.length / 4;
    let [left, top, right, bottom, extent] = [Infinity, Infinity, -Infinity, -Infinity, 0];
    for (let k = 0; k < 4 * m; k += 4) {
      left = Math.min(left, boxes[k]);
      top = Math.min(top, boxes[k + 1]);
      right = Math.max(right, boxes[k + 2]);
      bottom = Math.max(bottom, boxes[k + 3]);
      extent += Math.max(boxes[k + 2] - boxes[k], boxes[k + 3] - boxes[k + 1]);
    }
    const width = Math.max(right - left, 1e-9);
    const height = Math.max(bottom - top, 1e-9);
    const cell = Math.max(Math.sqrt((width * height) / Math.max(m / 2, 1)), extent / Math.max(m, 1), width / 1024, height / 1024);
    Object.assign(this, { left, top, cell, columns: Math.floor(width / cell) + 1, rows: Math.floor(height / cell) + 1 });
    // Two sweeps over the boxes' cells: count, then fill.
    const starts = new Int32Array(this.columns * this.rows + 1);
    const items = [];
    for (const fill of [false, true]) {
      for (let k = 0; k < m; ++k) {
        const c0 = this.column(boxes[4 * k]);
        const c1 = this.column(boxes[4 * k + 2]);
        const r1 = this.row(boxes[4 * k + 3]);
        for (let r = this.row(boxes[4 * k + 1]); r <= r1; ++r)
          for (let c = c0; c <= c1; ++c) {
            if (fill) items[0][starts[r * this.columns + c]++] = k;
            else ++starts[r * this.columns + c + 1];
          }
      }
      if (!fill) {
        for (let c = 1; c < starts.length; ++c) starts[c] += starts[c - 1];
        items.push(new Int32Array(starts[starts.length - 1]));
      }
    }
    // Filling moved each cell's start to the next cell's: move them back.
    starts.copyWithin(1, 0, starts.length - 1);
    starts[0] = 0;
    this.items = items[0];
    this.starts = starts;
  }

  column(x) {
    return Math.min(Math.max(Math.floor((x - this.left) / this.cell), 0), this.columns - 1);
  }

  row(y) {
    return Math.min(Math.max(Math.floor((y - this.top) / this.cell), 0), this.rows - 1);
  }

  // The boxes that may lie within `radius` of (x, y), in increasing order, each once.
  near(x, y, radius) {
    const pad = radius * (1 + 1e-9) + 1e-9;
    const [c0, c1, r1] = [this.column(x - pad), this.column(x + pad), this.row(y + pad)];
    const found = [];
    for (let r = this.row(y - pad); r <= r1; ++r)
      for (let c = c0; c <= c1; ++c) {
        const cellIndex = r * this.columns + c;
        for (let j = this.starts[cellIndex]; j < this.starts[cellIndex + 1]; ++j) found.push(this.items[j]);
      }
    found.sort((a, b) => a - b);
    return found.filter((k, j) => j === 0 || k !== found[j - 1]);
  }
}

function pointGrid(points) {
  const boxes = new Float64Array(4 * points.length);
  points.forEach(([x, y], k) => {
    boxes[4 * k] = boxes[4 * k + 2] = x;
    boxes[4 * k + 1] = boxes[4 * k + 3] = y;
  });
  return new BoxGrid(boxes);
}

// Grids made once per places array (a formation's, never changed once made: edits make new ones).
const placeGrids = new WeakMap();
function gridOfPlaces(places) {
  if (!placeGrids.has(places)) placeGrids.set(places, pointGrid(places));
  return placeGrids.get(places);
}

// The paths' segments of a result; segment (n - 1 - i) * (S - 1) + (s - 1) joins samples s - 1 and s
// of dancer i (S samples), numbered in the order a search from the last dancer to the first takes.
const segmentGrids = new WeakMap();
function gridOfSegments(result) {
  if (!segmentGrids.has(result)) {
    const { times, points } = sampleTrajectories(result);
    const perDancer = times.length - 1;
    const boxes = new Float64Array(4 * points.length * perDancer);
    points.forEach((flat, i) => {
      for (let s = 1; s < times.length; ++s) {
        const box = 4 * ((points.length - 1 - i) * perDancer + s - 1);
        boxes[box] = Math.min(flat[2 * s - 2], flat[2 * s]);
        boxes[box + 1] = Math.min(flat[2 * s - 1], flat[2 * s + 1]);
        boxes[box + 2] = Math.max(flat[2 * s - 2], flat[2 * s]);
        boxes[box + 3] = Math.max(flat[2 * s - 1], flat[2 * s + 1]);
      }
    });
    segmentGrids.set(result, new BoxGrid(boxes));
  }
  return segmentGrids.get(result);
}

// The dancers' places at the time shown, and their grid, for the last result and time asked.
let figures = { result: null, time: null, places: null, grid: null };
function figuresAt(result, time) {
  if (figures.result !== result || figures.time !== time) {
    const places = Array.from({ length: result.n }, (_, i) => positionAt(result.frames, result.n, i, time, result.times));
    figures = { result, time, places, grid: pointGrid(places) };
  }
  return figures;
}

// The point of a drawn path nearest the canvas point within reach (CSS pixels), or null.
export function nearestOnTrajectory(result, view, canvasPoint, reach) {
  const { times, points } = sampleTrajectories(result);
  const perDancer = times.length - 1;
  let best = null;
  let bestSquared = reach * reach;
  const [x, y] = view.toStage(canvasPoint);
  for (const segment of gridOfSegments(result).near(x, y, reach / view.scale)) {
    const i = points.length - 1 - Math.floor(segment / perDancer);
    const s = (segment % perDancer) + 1;
    const flat = points[i];
    const previous = view.toCanvas([flat[2 * s - 2], flat[2 * s - 1]]);
    const here = view.toCanvas([flat[2 * s], flat[2 * s + 1]]);
    const [squared, u] = closestOnSegment(canvasPoint, previous, here);
    if (squared < bestSquared) {
      bestSquared = squared;
      best = { dancer: i, t: times[s - 1] + (times[s] - times[s - 1]) * u };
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
  const [stageX, stageY] = view.toStage(point);
  const others = formationsInOrder(choreography).filter((f) => f !== formation);
  const marksOf = (f, within) => {
    const places = placesOf(choreography, f);
    for (const dancer of gridOfPlaces(places).near(stageX, stageY, within / view.scale)) consider(places[dancer], { kind: 'mark', formation: f, dancer }, within);
  };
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
    const { places, grid } = figuresAt(result, time);
    for (const dancer of grid.near(stageX, stageY, reach / view.scale)) consider(places[dancer], { kind: 'figure', dancer, t: time, at: places[dancer] }, reach);
    if (best) return best;
  }
  const trajectory = nearestOnTrajectory(result, view, point, reach - radius + 6);
  return trajectory ? { kind: 'trajectory', ...trajectory } : null;
}
