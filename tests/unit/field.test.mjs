// SPDX-License-Identifier: MIT
// On a football field: speeds as drill software gives them ("N to 5": steps a count to cover the
// five yards between yard lines), on cases computed by hand and checked by the core; and the grid a
// dragged place snaps to (half metres, feet, or the marchers' 8-to-5 steps on a field).
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { gridSteps, snapToGrid } from '../../web/piece/stage-units.js';
import { describeWarning, fastestWords, stepsToFive } from '../../web/panels/warnings.js';
import { solver } from './core.mjs';

test('N to 5 by hand: 22.5-inch steps are 8 to 5, 45-inch steps 4 to 5, standing still has none', () => {
  const inch = 0.0254;
  assert.equal(stepsToFive(22.5 * inch), '8 to 5');
  assert.equal(stepsToFive(45 * inch), '4 to 5');
  assert.equal(stepsToFive(30 * inch), '6 to 5');
  // 5 yards = 180 inches in 28 inches a count: 6.43 counts.
  assert.equal(stepsToFive(28 * inch), '6.4 to 5');
  assert.equal(stepsToFive(0), null);
  assert.equal(stepsToFive(5e-324), null, 'no infinite step count');
});

test('the speed warnings on a field say N to 5, from the core’s checks', () => {
  // The field preset: 2.5 file units to the foot. Over 8 counts at 120 bpm (4 s), in straight lines
  // at constant speed: Ana covers 15 ft (5 yards: 8 steps of 22.5 in, 0.5715 m a count, 1.143 m/s),
  // Bo 30 ft (4 to 5, 2.286 m/s); the speed limit of 1 m/s lists both.
  const piece = {
    start: [[100, 100], [100, 200]],
    end: [[100 + 15 * 2.5, 100], [100 + 30 * 2.5, 200]],
    dancers: [{ name: 'Ana', color: '' }, { name: 'Bo', color: '' }],
    settings: { motion: 'linear' },
    stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, corner: [0, 0] },
    timing: { tempo: 120, counts: 8 },
    limits: { spacing: 0.5, speed: 1 },
  };
  const { choreography } = solver.validate(JSON.stringify(piece));
  const checks = solver.check(choreography, solver.solveFlat(choreography));
  assert.equal(checks.speed.length, 2);
  const [ana, bo] = checks.speed;
  assert.ok(Math.abs(ana.perCount - 0.5715) < 1e-9 && Math.abs(ana.speed - 1.143) < 1e-9, JSON.stringify(ana));
  assert.match(describeWarning(piece, ana), /^Ana: 1\.14 m\/s \(0\.57 m a count, 8 to 5\) at /);
  assert.match(describeWarning(piece, bo), /^Bo: 2\.29 m\/s \(1\.14 m a count, 4 to 5\) at /);
  assert.equal(fastestWords(piece, checks.fastest), '2.29 m/s, 4 to 5');
  // On a stage in metres, metres only.
  const metres = { ...piece, stage: { ...piece.stage, unit: 'm' } };
  assert.match(describeWarning(metres, ana), /^Ana: 1\.14 m\/s \(0\.57 m a count\) at /);
  assert.equal(fastestWords(metres, checks.fastest), '2.29 m/s');
});

test('snapping to the grid: the nearest point of the finest grid drawn, counted from the corner', () => {
  const dance = { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [10, -20] };
  assert.deepEqual(gridSteps(dance), [0.5, 1]);
  // Half a metre is 25 file units, drawn at a view of 1 pixel a unit; (47, 1) is nearest (35, 5).
  assert.deepEqual(snapToGrid(dance, 1, [47, 1]), [35, 5]);
  // Zoomed out to 0.2 pixels a unit, half metres (5 px) are not drawn: whole metres (50 units).
  assert.deepEqual(snapToGrid(dance, 0.2, [47, 1]), [60, -20]);
  const field = { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, corner: [0, 0] };
  // A marcher's step is 22.5 in = 1.875 ft = 4.6875 units: the goal line (30 ft) is step 16.
  assert.deepEqual(gridSteps(field), [1.875, 15]);
  assert.deepEqual(snapToGrid(field, 2, [75.5, 149]), [16 * 4.6875, 32 * 4.6875]);
  // Zoomed out, the 5 yards between yard lines: 37.5 units.
  assert.deepEqual(snapToGrid(field, 0.5, [75.5, 140]), [75, 150]);
});
