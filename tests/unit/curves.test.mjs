// SPDX-License-Identifier: MIT
// curves.js: the drawn and animated path through the computed frames passes through every frame at
// its own time, is exact on straight uniform motion, and samples every frame.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { catmullRom, frameTimes, positionAt, positionsAt, sampleTimes, sampleTrajectories } from '../../web/stage/curves.js';
import { random } from './core.mjs';

// n dancers' frames flattened as the solver gives them: frame k holds n (x, y) pairs.
const flatten = (frames) => Float64Array.from(frames.flat(2));

test('the path passes through each frame at its time, evenly spaced or given', () => {
  const next = random(7);
  const frames = Array.from({ length: 9 }, () => [[next() * 800, next() * 500], [next() * 800, next() * 500]]);
  const flat = flatten(frames);
  const even = frameTimes(9);
  const uneven = Float64Array.from([0, 0.05, 0.2, 0.33, 0.4, 0.41, 0.7, 0.9, 1]);
  for (const times of [null, uneven]) {
    frames.forEach((frame, k) => {
      const t = (times ?? even)[k];
      for (let i = 0; i < 2; ++i) assert.deepEqual(positionAt(flat, 2, i, t, times), frame[i], `frame ${k}, dancer ${i}`);
    });
  }
  assert.deepEqual(positionAt(flat, 2, 0, -1), frames[0][0], 'before the start: the start');
  assert.deepEqual(positionAt(flat, 2, 1, 2), frames[8][1], 'after the end: the end');
});

// Every dancer at once (a crowd in playback) is every dancer alone, to the bit, and passes through
// the frames at their times.
test('all the dancers at a time are each dancer at that time', () => {
  const next = random(11);
  const frames = Array.from({ length: 7 }, () => Array.from({ length: 5 }, () => [next() * 800, next() * 500]));
  const flat = flatten(frames);
  const uneven = Float64Array.from([0, 0.1, 0.15, 0.5, 0.6, 0.95, 1]);
  for (const times of [null, uneven]) {
    for (const t of [-0.5, 0, 0.07, 0.1, 0.33, 0.5, 0.61, 0.99, 1, 1.5]) {
      const all = positionsAt(flat, 5, t, times);
      assert.equal(all.length, 10);
      for (let i = 0; i < 5; ++i) assert.deepEqual([all[2 * i], all[2 * i + 1]], positionAt(flat, 5, i, t, times), `t = ${t}, dancer ${i}`);
    }
    frameTimes(7, times).forEach((t, k) => assert.deepEqual([...positionsAt(flat, 5, t, times)], frames[k].flat(), `frame ${k}`));
  }
});

test('uniform straight motion is reproduced between frames', () => {
  // Equal steps along a line: the centripetal spline of equally spaced collinear points is the line.
  const frames = Array.from({ length: 6 }, (_, k) => [[10 + 30 * k, 20 + 12 * k]]);
  const flat = flatten(frames);
  for (const t of [0.03, 0.21, 0.5, 0.77, 0.99]) {
    const [x, y] = positionAt(flat, 1, 0, t);
    assert.ok(Math.abs(x - (10 + 150 * t)) < 1e-9 && Math.abs(y - (20 + 60 * t)) < 1e-9, `t = ${t}: ${x}, ${y}`);
  }
  // Two frames only: a straight line.
  assert.deepEqual(positionAt(Float64Array.from([0, 0, 10, 20]), 1, 0, 0.25), [2.5, 5]);
});

test('a Catmull-Rom segment starts and ends at its inner points, even where points repeat', () => {
  const [p0, p1, p2, p3] = [[0, 0], [1, 1], [1, 1], [3, 0]];
  assert.deepEqual(catmullRom(p0, p1, p2, p3, 0), p1);
  assert.deepEqual(catmullRom(p0, p1, p2, p3, 1), p2);
  assert.ok(catmullRom(p0, p1, p2, p3, 0.5).every(Number.isFinite), 'a dancer standing still gives no NaN');
});

test('sampled times hold every frame time and steps - 1 evenly spaced times between', () => {
  const times = sampleTimes(4, null, 4);
  assert.equal(times.length, 3 * 4 + 1);
  [0, 1 / 3, 2 / 3, 1].forEach((t, k) => assert.ok(Math.abs(times[4 * k] - t) < 1e-15));
  assert.ok(times.every((t, s) => s === 0 || t > times[s - 1]));
  const result = { n: 1, frames: Float64Array.from([0, 0, 3, 3, 6, 6, 9, 9]) };
  const samples = sampleTrajectories(result, 4);
  assert.equal(sampleTrajectories(result, 4), samples, 'sampled once per result');
  assert.equal(samples.points[0].length, 2 * times.length);
});

// A crowd's paths take one step a segment: the samples are the frames, and with given frame times
// the very points the spline passes at those times; two steps put the spline's midpoints between.
test('one step a segment samples each dancer at every frame', () => {
  const next = random(5);
  const frames = Array.from({ length: 6 }, () => Array.from({ length: 3 }, () => [next() * 800, next() * 500]));
  const uneven = Float64Array.from([0, 0.1, 0.3, 0.35, 0.8, 1]);
  for (const times of [null, uneven]) {
    const result = { n: 3, frames: flatten(frames), times };
    const { points } = sampleTrajectories(result, 1);
    for (let i = 0; i < 3; ++i) {
      assert.deepEqual([...points[i]], frames.flatMap((frame) => frame[i]), `dancer ${i}`);
      if (times) frameTimes(6, times).forEach((t, k) => assert.deepEqual([points[i][2 * k], points[i][2 * k + 1]], positionAt(result.frames, 3, i, t, times)));
    }
    const two = sampleTrajectories({ ...result }, 2).points[1];
    assert.deepEqual([two[2], two[3]], positionAt(result.frames, 3, 1, (frameTimes(6, times)[0] + frameTimes(6, times)[1]) / 2, times), 'the midpoint of the first segment');
  }
});
