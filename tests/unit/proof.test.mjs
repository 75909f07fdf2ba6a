// SPDX-License-Identifier: MIT
// proof.js's words for the core's separation proof, on results the core computes (the key
// formations, pins and ends held closer than the limit, a margin under a centimetre, one dancer),
// and the limits a piece takes on a stage preset.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { proofParts } from '../../web/panels/proof.js';
import { DRONE_LIMITS, limitsOnPreset, PRESETS } from '../../web/piece/stage-units.js';
import { withDefaults } from '../../web/piece/state.js';
import { solver } from './core.mjs';

// The line as the page shows it, as text.
const proofText = (parts) => parts.map(({ text }) => text).join('');

const proofOf = (choreography) => solver.check(choreography, solver.solveFlat(choreography)).proof;

// On a 12 x 8 m stage at 50 units to the metre, 8 counts at 120 bpm.
const piece = (fields) => withDefaults({ stage: { width: 12, depth: 8 }, dancers: [{ name: 'Ana' }, { name: 'Bo' }, { name: 'Cy' }], ...fields });

test('held places closer than the limit: the key formation and the pins named, the rest counted', () => {
  // In the key formation at t = 0.5 (count 5) Bo and Cy are 30 units (0.6 m) apart; pins at t = 0.25
  // (count 3) put Ana and Cy 15 units (0.3 m) apart.
  const choreography = piece({
    start: [[0, 0], [200, 0], [400, 0]],
    end: [[0, 300], [200, 300], [400, 300]],
    formations: [{ t: 0.5, at: [[0, 150], [200, 150], [230, 150]] }],
    pins: [{ dancer: 0, t: 0.25, at: [100, 100] }, { dancer: 2, t: 0.25, at: [115, 100] }],
  });
  const proof = proofOf(choreography);
  assert.equal(proof.kept, false);
  assert.deepEqual(proof.forbidding.map(({ dancers, held }) => [dancers, held]), [[[0, 2], 'pins'], [[1, 2], 'formation']]);
  const parts = proofParts(choreography, proof);
  const text = proofText(parts);
  assert.match(text, /^Not apart: 0\.\d\d m under the 0\.75 m limit\. Closest: /);
  assert.match(text, / The places held forbid it: Ana and Cy: 0\.30 m apart by their pins at 1-3 · 1\.0 s And 1 more pair\.$/);
  // Each pair is a pick of its dancers and time; the rest is text.
  const picks = parts.filter(({ pick }) => pick).map(({ pick }) => pick);
  assert.equal(picks.length, 2);
  assert.deepEqual(picks[1], { dancers: [0, 2], distance: proof.forbidding[0].distance, t: 0.25 });
  // Only the key formation's pair: its number and time.
  const formationOnly = { ...proof, forbidding: proof.forbidding.slice(1) };
  assert.match(proofText(proofParts(choreography, formationOnly)), /forbid it: Bo and Cy: 0\.60 m apart in key formation 1 \(1-5 · 2\.0 s\)$/);
  assert.match(proofText(proofParts(choreography, proof, { forbiddingTotal: 7 })), /And 6 more pairs\.$/);
});

test('a margin under a centimetre is not 0.00 m; straight lines of another pair are named; one dancer', () => {
  // Ana and Bo pass 40 units (0.8 m) apart in straight lines: over a limit of 0.797 m by 3 mm.
  const choreography = piece({ start: [[0, 0], [200, 40], [500, 300]], end: [[200, 0], [0, 40], [500, 300]], settings: { motion: 'linear' }, limits: { spacing: 0.797 } });
  const proof = proofOf(choreography);
  assert.equal(proof.kept, true);
  const text = proofText(proofParts(choreography, proof, { straightDrawn: true }));
  assert.equal(text, 'Apart: every pair at least 0.797 m apart all dance long, by 0.0030 m. Closest: Ana and Bo: 0.80 m apart at 1-5 · 2.0 s These are the straight lines: choose Steadied to compare.');
  // The steadied paths' closest pair beside the straight lines drawn, named where it is another.
  const beside = (dancers) => proofText(proofParts(choreography, proof, { straightDrawn: true, steadied: { dancers, distance: 0.9, t: 0.5 } }));
  assert.match(beside([0, 1]), / These are the straight lines; steadied: 0\.90 m\.$/);
  assert.match(beside([0, 2]), / These are the straight lines; steadied: 0\.90 m, Ana and Cy\.$/);
  const other = { ...proof, straight: { ...proof.straight, dancers: [1, 2], distance: 0.5 } };
  assert.match(proofText(proofParts(choreography, other)), / Straight lines: 0\.50 m, Bo and Cy\.$/);

  const one = piece({ start: [[0, 0]], end: [[100, 0]], dancers: [] });
  assert.equal(proofText(proofParts(one, proofOf(one))), 'One dancer: no pair to keep apart.');
});

test('the drone area sets the drones’ limits; a stage or a field keeps the piece’s, or a performer’s after the drones’', () => {
  const drones = PRESETS.find(({ id }) => id === 'drones');
  const dance = PRESETS.find(({ id }) => id === 'dance');
  const field = PRESETS.find(({ id }) => id === 'field');
  const defaults = solver.validate('{"start": [[0, 0]], "end": [[0, 0]]}').choreography.limits;
  assert.deepEqual(defaults, { spacing: 0.75, speed: 3, acceleration: 4 });
  assert.deepEqual(limitsOnPreset(defaults, drones), { spacing: 3, speed: 10, acceleration: 4 });
  assert.deepEqual(limitsOnPreset({ ...DRONE_LIMITS }, dance), defaults);
  assert.deepEqual(limitsOnPreset({ ...DRONE_LIMITS }, field), defaults);
  const own = { spacing: 1.2, speed: 2, acceleration: 3 };
  assert.equal(limitsOnPreset(own, field), own);
  assert.equal(limitsOnPreset(own, dance), own);
  // Every limit the drones' but one: the piece's own, kept.
  const almost = { ...DRONE_LIMITS, speed: 9 };
  assert.equal(limitsOnPreset(almost, dance), almost);
});
