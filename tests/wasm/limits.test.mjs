// SPDX-License-Identifier: MIT
// The limits of the file format are stated three times for people (the README's "Limits:"
// paragraph, the "Limits:" paragraph of `samba-choreo --help`) and once for the page (the
// WebAssembly module's `_rules`, which the page reads every bound from): each statement must name
// every limit `_rules` exports, with its value, and no other number.
//
// Needs build-scripts/build-wasm.sh (web/wasm/) and the native build (build/native/samba-choreo).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { createSolver } from '../../web/solver/samba.js';

const root = fileURLToPath(new URL('../../', import.meta.url));
const solver = await createSolver({ wasmBinary: readFileSync(join(root, 'web/wasm/samba-core.wasm')) });
const exported = solver.rules.limits;

// A number as the README (10,000) or the tool (10000) writes it.
const N = '(-?[\\d,]*\\.?\\d+(?:e-?\\d+)?)';
const number = (text) => Number(text.replace(/,/g, ''));
const MIB = 1024 * 1024;

// Each phrase of a limits paragraph and the limits of `_rules` its numbers are, in order.
const PHRASES = [
  [`a title of at most ${N} characters`, ['maxTitleCharacters']],
  [`a dancer's name of at most ${N},`, ['maxNameCharacters']],
  [`1 to ${N} dancers`, ['maxDancers']],
  [`\\|coordinate\\| <= ${N};`, ['maxCoordinate']],
  [`at most ${N} links, ${N} pins and ${N} key formations`, ['maxLinks', 'maxPins', 'maxFormations']],
  [`frames 1\\.\\.${N};`, ['maxFrames']],
  [`radius in \\[${N}, ${N}\\]`, ['minRadius', 'maxRadius']],
  [`spread 1\\.\\.${N};`, ['maxSpread']],
  [`maxPasses 0\\.\\.${N};`, ['maxPasses']],
  [`stage width and depth ${N}\\.\\.${N},`, ['minStageSize', 'maxStageSize']],
  [`scale ${N}\\.\\.${N},`, ['minStageScale', 'maxStageScale']],
  [`\\|corner\\| <= ${N};`, ['maxCorner']],
  [`tempo ${N}\\.\\.${N};`, ['minTempo', 'maxTempo']],
  [`counts 1\\.\\.${N};`, ['maxCounts']],
  [`\\|offset\\| <= ${N} s;`, ['maxOffset']],
  [`audio name at most ${N} bytes;`, ['maxAudioNameBytes']],
  [`spacing limit in \\(0, ${N}\\] m;`, ['maxSpacing']],
  [`speed limit in \\(0, ${N}\\] m/s;`, ['maxSpeed']],
  [`acceleration limit in \\(0, ${N}\\] m/s(?:²|\\^2);`, ['maxAcceleration']],
  [`input at most ${N} MiB\\.`, ['maxInputBytes'], MIB],
];

// The limits a paragraph states, by the name `_rules` gives them; fails on a phrase missing, or on
// a number no phrase accounts for.
function statedLimits(paragraph) {
  let text = paragraph.replace(/\s+/g, ' ');
  const stated = {};
  for (const [pattern, names, unit = 1] of PHRASES) {
    const found = new RegExp(pattern).exec(text);
    assert.ok(found, `no "${pattern}" in: ${text}`);
    names.forEach((name, k) => (stated[name] = number(found[k + 1]) * unit));
    text = text.replace(found[0], '');
  }
  // The two bounds that are part of a setting's meaning rather than limits: a step is a fraction of
  // the way, a tolerance is not negative.
  text = text.replace('step in (0, 1];', '').replace('tolerance >= 0;', '');
  assert.doesNotMatch(text, /\d/, `a number no limit of _rules accounts for: ${text}`);
  return stated;
}

// The paragraph of `text` that begins with "Limits:".
function limitsParagraph(text) {
  const found = text.split(/\n[ \t]*\n/u).find((paragraph) => paragraph.startsWith('Limits:'));
  assert.ok(found, 'no "Limits:" paragraph');
  return found;
}

test('the README states every limit of _rules, at its value', () => {
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  assert.deepEqual(statedLimits(limitsParagraph(readme)), exported);
});

test('samba-choreo --help states every limit of _rules, at its value', () => {
  const usage = execFileSync(join(root, 'build/native/samba-choreo'), ['--help'], { encoding: 'utf8' });
  assert.deepEqual(statedLimits(limitsParagraph(usage)), exported);
  assert.doesNotMatch(usage, /\{\w+\}/u, 'a placeholder of the usage left unreplaced');
});

test('each limit of _rules is the edge of what the core accepts', () => {
  // One step past each bound is refused by the core's validator, the bound itself accepted: the
  // exported numbers are the ones the checks use.
  const piece = (fields) => JSON.stringify({ start: [[0, 0]], end: [[0, 0]], ...fields });
  const accepts = (fields) => {
    try {
      solver.validate(piece(fields));
      return true;
    } catch {
      return false;
    }
  };
  const cases = [
    ['maxTitleCharacters', (n) => ({ title: 'é'.repeat(n) })],
    ['maxNameCharacters', (n) => ({ dancers: [{ name: '😀'.repeat(n) }] })],
    ['maxCoordinate', (x) => ({ start: [[x, 0]] })],
    ['maxFrames', (n) => ({ settings: { frames: n } })],
    ['maxSpread', (n) => ({ settings: { spread: n } })],
    ['maxPasses', (n) => ({ settings: { maxPasses: n } })],
    ['maxRadius', (r) => ({ settings: { radius: r } })],
    ['maxStageSize', (w) => ({ stage: { width: w } })],
    ['maxStageScale', (s) => ({ stage: { scale: s } })],
    ['maxCorner', (x) => ({ stage: { corner: [x, 0] } })],
    ['maxTempo', (t) => ({ timing: { tempo: t } })],
    ['maxCounts', (n) => ({ timing: { counts: n } })],
    ['maxOffset', (s) => ({ timing: { offset: s } })],
    ['maxAudioNameBytes', (n) => ({ timing: { audio: 'a'.repeat(n) } })],
    ['maxSpacing', (m) => ({ limits: { spacing: m } })],
    ['maxSpeed', (m) => ({ limits: { speed: m } })],
    ['maxAcceleration', (m) => ({ limits: { acceleration: m } })],
  ];
  const past = (x) => (Number.isInteger(x) && x < 2 ** 31 ? x + 1 : x * (1 + 1e-9));
  for (const [name, fields] of cases) {
    assert.ok(accepts(fields(exported[name])), `${name} = ${exported[name]} refused`);
    assert.ok(!accepts(fields(past(exported[name]))), `past ${name} accepted`);
  }
  for (const [name, fields] of [
    ['minRadius', (r) => ({ settings: { radius: r } })],
    ['minStageSize', (d) => ({ stage: { depth: d } })],
    ['minStageScale', (s) => ({ stage: { scale: s } })],
    ['minTempo', (t) => ({ timing: { tempo: t } })],
  ]) {
    assert.ok(accepts(fields(exported[name])), `${name} = ${exported[name]} refused`);
    assert.ok(!accepts(fields(exported[name] * (1 - 1e-9))), `below ${name} accepted`);
  }
});
