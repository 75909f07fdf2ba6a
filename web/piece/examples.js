// SPDX-License-Identifier: MIT
// examples.js: the paper's configurations (Rossignac, Luffel, Vinacua 2012), in stage units like the
// paper's pixels on a stage of 800 x 500, radius 150. The paper prints no coordinates, so these are
// re-creations of what its figures show.
import { engineNeutral, withDefaults } from './state.js';

function ring(count, center, radius, firstAngle = 0) {
  return Array.from({ length: count }, (_, i) => {
    const angle = firstAngle + (2 * Math.PI * i) / count;
    return [engineNeutral(center[0] + radius * Math.cos(angle)), engineNeutral(center[1] + radius * Math.sin(angle))];
  });
}

function chain(count) {
  return Array.from({ length: count - 1 }, (_, i) => [i, i + 1]);
}

function lineToCircle() {
  const count = 12;
  const start = Array.from({ length: count }, (_, i) => [100 + (600 * i) / (count - 1), 400]);
  return withDefaults({ start, end: ring(count, [400, 220], 160, Math.PI), links: [...chain(count), [count - 1, 0]] });
}

// Figure 4: a group given only its start (left) and end (right) formations: a block of four rows
// becomes a wedge, each dancer holding hands with its row neighbours.
function figure4() {
  const rows = 4;
  const columns = 5;
  const start = [];
  const end = [];
  const links = [];
  for (let r = 0; r < rows; ++r) {
    for (let c = 0; c < columns; ++c) {
      const i = r * columns + c;
      start.push([90 + 45 * c, 130 + 70 * r]);
      end.push([500 + 50 * c + 15 * r, 60 + 55 * r + 22 * c + (r > 1 ? 60 : 0)]);
      if (c > 0) links.push([i - 1, i]);
      if (r > 0) links.push([i - columns, i]);
    }
  }
  return withDefaults({ start, end, links });
}

// Figure 7: two disjoint clusters that swap sides; after the first pass they come closer (11.6
// units at the closest) than after the later passes (18.3), which push them apart.
function figure7() {
  const left = ring(6, [190, 210], 40).concat([[190, 210]]);
  const right = ring(6, [610, 290], 40).concat([[610, 290]]);
  const shift = (points, dx) => points.map(([x, y]) => [x + dx, y]);
  const start = left.concat(right);
  const end = shift(left, 400).concat(shift(right, -400));
  const clusterLinks = (first) => [...ring(6, [0, 0], 1).map((_, i) => [first + i, first + ((i + 1) % 6)]), [first, first + 6]];
  return withDefaults({ start, end, links: [...clusterLinks(0), ...clusterLinks(7)] });
}

// Three formations: a line becomes a circle at half time (a key formation), then a V at the end.
function lineCircleV() {
  const count = 9;
  const start = Array.from({ length: count }, (_, i) => [120 + (560 * i) / (count - 1), 420]);
  // Around the circle in line order: the middle dancer lowest, the outer ones meeting at the top.
  const circle = Array.from({ length: count }, (_, i) => {
    const angle = Math.PI / 2 - (2 * Math.PI * (i - (count - 1) / 2)) / count;
    return [engineNeutral(400 + 130 * Math.cos(angle)), engineNeutral(250 + 130 * Math.sin(angle))];
  });
  // The V opens upward: its point (the middle dancer) is lowest.
  const end = Array.from({ length: count }, (_, i) => {
    const arm = i - (count - 1) / 2;
    return [400 + 65 * arm, 380 - 55 * Math.abs(arm)];
  });
  return withDefaults({ start, end, formations: [{ t: 0.5, at: circle }] });
}

// A drone show: 1000 drones (no hands held) rise from a grid of 40 x 25 on the ground to a heart in
// the sky, five nested outlines of it. Both formations are listed from left to right, so each drone
// flies to a place above or near its own; "Assign end places" then gives them the least travel.
// Radius 40: about thirty neighbours each, as dense a crowd steadies in its own swirls.
function droneShow() {
  const columns = 40;
  const rows = 25;
  const grid = [];
  for (let c = 0; c < columns; ++c) for (let r = 0; r < rows; ++r) grid.push([160 + (480 * c) / (columns - 1), 360 + (120 * r) / (rows - 1)]);
  const heart = [];
  const outlines = [1, 0.8, 0.6, 0.4, 0.2];
  const total = outlines.reduce((sum, scale) => sum + scale, 0);
  outlines.forEach((scale, k) => {
    const count = k === outlines.length - 1 ? grid.length - heart.length : Math.round((grid.length * scale) / total);
    for (let j = 0; j < count; ++j) {
      const t = (2 * Math.PI * j) / count;
      const x = 16 * Math.sin(t) ** 3;
      const y = 13 * Math.cos(t) - 5 * Math.cos(2 * t) - 2 * Math.cos(3 * t) - Math.cos(4 * t);
      heart.push([engineNeutral(400 + 9 * scale * x), engineNeutral(160 - 9 * scale * y)]);
    }
  });
  const leftToRight = (a, b) => a[0] - b[0] || a[1] - b[1];
  return withDefaults({
    start: grid,
    end: heart.sort(leftToRight),
    links: [],
    settings: { radius: 40 },
    // Two file units to the metre: the drones stand 6 x 2.5 m apart on the ground and about 1.2 m
    // apart along the heart's outlines, which the heart's minute of flight at 60 bpm reaches at a
    // few metres per second; warned below 1 m and above 8 m/s, as drone shows are.
    stage: { width: 250, depth: 250, unit: 'm', audience: 'none', scale: 2, corner: [150, 20] },
    timing: { tempo: 60, counts: 60 },
    limits: { spacing: 1, speed: 8 },
  });
}

export const EXAMPLES = [
  { id: 'figure-4', title: 'Figure 4: a group', make: figure4 },
  { id: 'line-to-circle', title: 'A line to a circle', make: lineToCircle },
  {
    id: 'figure-1a',
    title: 'Figure 1a: one dancer',
    make: () => withDefaults({ start: [[150, 300]], end: [[650, 200]] }),
  },
  {
    id: 'figure-1b',
    title: 'Figure 1b: two dancers, constant distance',
    make: () => withDefaults({ start: [[200, 300], [320, 300]], end: [[560, 140], [560, 260]], settings: { motion: 'spiral' } }),
  },
  {
    id: 'figure-1c',
    title: 'Figure 1c: two dancers, distance changes',
    make: () => withDefaults({ start: [[180, 320], [260, 320]], end: [[520, 120], [660, 260]], settings: { motion: 'spiral' } }),
  },
  {
    id: 'figure-1d',
    title: 'Figure 1d: three dancers (SAM)',
    make: () =>
      withDefaults({
        start: [[120, 380], [260, 380], [150, 260]],
        end: [[560, 120], [640, 250], [480, 220]],
        links: [[0, 1], [1, 2], [2, 0]],
        settings: { motion: 'sam' },
      }),
  },
  {
    id: 'figure-2',
    title: 'Figure 2: two dancers compared',
    make: () => withDefaults({ start: [[150, 330], [260, 230]], end: [[580, 160], [660, 360]], settings: { motion: 'linear' } }),
  },
  {
    id: 'figure-3',
    title: 'Figure 3: one dancer stays in place',
    make: () => withDefaults({ start: [[400, 260], [200, 300]], end: [[400, 260], [560, 120]], settings: { motion: 'linear' } }),
  },
  { id: 'figure-7', title: 'Figure 7: two clusters', make: figure7 },
  { id: 'line-circle-v', title: 'Three formations: a line, a circle, a V', make: lineCircleV },
  { id: 'drone-show', title: 'A drone show: 1000 drones, a grid to a heart', make: droneShow },
];

// The example's piece, titled as the menu names it.
export function example(id) {
  const entry = EXAMPLES.find((candidate) => candidate.id === id) ?? EXAMPLES[0];
  return { ...entry.make(), title: entry.title };
}
