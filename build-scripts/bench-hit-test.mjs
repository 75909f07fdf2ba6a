// SPDX-License-Identifier: MIT
// bench-hit-test.mjs: how long the stage takes to find what a press is on (web/stage/hit-test.js)
// in a crowd of 10,000 dancers, under Node: random start and end places on the 800 x 500 stage,
// straight paths of 32 frames, the view fitted to an 1200 x 800 canvas. Times the sampling of the
// paths (done for their drawing anyway), the first press after a new result (it makes the grids of
// the places and of the dancers at the time shown), the first search of the paths (it makes the
// grid of their segments), then 2000 presses at random points, with the time shown (dancers between
// formations) and with the end formation edited.
//
//   node build-scripts/bench-hit-test.mjs [DANCERS]     (default 10000)
import { sampleTrajectories } from '../web/stage/curves.js';
import { hitTest, nearestOnTrajectory } from '../web/stage/hit-test.js';
import { ViewTransform } from '../web/stage/view.js';

const n = Number(process.argv[2] ?? 10000);
let seed = 7;
const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
const start = Array.from({ length: n }, () => [800 * random(), 500 * random()]);
const end = Array.from({ length: n }, () => [800 * random(), 500 * random()]);
const frames = new Float64Array(2 * n * 32);
for (let k = 0; k < 32; ++k)
  for (let i = 0; i < n; ++i) frames.set([start[i][0] + ((end[i][0] - start[i][0]) * k) / 31, start[i][1] + ((end[i][1] - start[i][1]) * k) / 31], 2 * (k * n + i));
const choreography = { start, end, pins: [], links: [], dancers: [] };
const view = new ViewTransform();
view.resize(1200, 800);
view.fit({ left: 0, top: 0, right: 800, bottom: 500 });

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
for (const formation of [null, 'end']) {
  const result = { n, frames: frames.slice() }; // a new result: its grids are made at the first press
  const scene = { choreography, result, view, formation, time: 0.5 };
  let began = performance.now();
  sampleTrajectories(result);
  const sampling = performance.now() - began;
  began = performance.now();
  hitTest(scene, [600, 400], 'mouse');
  const first = performance.now() - began;
  began = performance.now();
  nearestOnTrajectory(result, view, [600, 400], 6);
  const firstPaths = performance.now() - began;
  const presses = [];
  for (let k = 0; k < 2000; ++k) {
    const point = [1200 * random(), 800 * random()];
    began = performance.now();
    hitTest(scene, point, 'mouse');
    presses.push(performance.now() - began);
  }
  console.log(JSON.stringify({ dancers: n, editing: formation ?? 'time shown', samplingMs: Number(sampling.toFixed(1)), firstPressMs: Number(first.toFixed(1)), firstPathSearchMs: Number(firstPaths.toFixed(1)), pressMsMedian: Number(median(presses).toFixed(3)), pressMsMax: Number(Math.max(...presses).toFixed(2)) }));
}
