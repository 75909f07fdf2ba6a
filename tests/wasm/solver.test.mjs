// SPDX-License-Identifier: MIT
// The WebAssembly solver through the same wrapper the page uses (web/solver/samba.js): it must
// compute the very bits of the native samba-choreo, report bad input as a SambaError with the
// core's message, and never hand out a non-finite coordinate.
//
// Needs build-scripts/build-wasm.sh (web/wasm/) and the native build (build/native/samba-choreo).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, describe, test } from 'node:test';
import { fileURLToPath } from 'node:url';

import { loadBenchCases } from '../../build-scripts/bench-cases.mjs';
import { MAX_TEXT_BYTES, SambaError, createSolver } from '../../web/solver/samba.js';

const root = fileURLToPath(new URL('../../', import.meta.url));
const nativeTool = join(root, 'build/native/samba-choreo');
const wasmBinary = readFileSync(join(root, 'web/wasm/samba-core.wasm'));

let solver;
let scratch;
before(async () => {
  solver = await createSolver({ wasmBinary });
  scratch = mkdtempSync(join(tmpdir(), 'samba-wasm-test-'));
});
after(() => rmSync(scratch, { recursive: true, force: true }));

function nativeSteady(choreography, name) {
  const file = join(scratch, `${name}.json`);
  writeFileSync(file, JSON.stringify(choreography));
  return JSON.parse(execFileSync(nativeTool, ['steady', file], { encoding: 'utf8', maxBuffer: 64 << 20 }));
}

// The bits of every number, so that -0 against 0 or a last-bit difference fails the comparison.
function bits(numbers) {
  return Array.from(new BigUint64Array(Float64Array.from(numbers).buffer), (word) => word.toString(16));
}

const ring = (count, cx, cy, radius, phase = 0) =>
  Array.from({ length: count }, (_, i) => [cx + radius * Math.cos(phase + (2 * Math.PI * i) / count), cy + radius * Math.sin(phase + (2 * Math.PI * i) / count)]);

// A fixed pseudo-random sequence (a linear congruential generator), the same in every run.
function randomPoints(count, seed) {
  let state = seed;
  const next = () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return (800 * state) / 2147483648;
  };
  return Array.from({ length: count }, () => [next(), next() * 0.6]);
}

// A crowd to itself shrunk to 0.7 and turned by 0.6 radians about (800, 800).
function shrunkAndTurned(start) {
  const [c, s] = [0.7 * Math.cos(0.6), 0.7 * Math.sin(0.6)];
  return { start, end: start.map(([x, y]) => [800 + c * (x - 800) - s * (y - 800), 800 + s * (x - 800) + c * (y - 800)]) };
}

const agreementCases = {
  'two dancers, spiral': { start: [[200, 300], [320, 300]], end: [[560, 140], [560, 260]], settings: { motion: 'spiral' } },
  'two dancers, dynamic': { start: [[150, 330], [260, 230]], end: [[580, 160], [660, 360]], settings: { motion: 'dynamic' } },
  'three dancers, sam': { start: [[120, 380], [260, 380], [150, 260]], end: [[560, 120], [640, 250], [480, 220]], settings: { motion: 'sam' } },
  'line to circle, samba': {
    start: Array.from({ length: 12 }, (_, i) => [100 + 50 * i, 400]),
    end: ring(12, 400, 220, 160, Math.PI),
  },
  'random group, lisama': { start: randomPoints(20, 7), end: randomPoints(20, 11), settings: { motion: 'lisama' } },
  // settings.apart moves pairs that come closer than straight lines would towards them (separation.h).
  'random group kept apart, samba': { start: randomPoints(30, 31), end: randomPoints(30, 37), settings: { apart: true } },
  'random group, samba fixed spread, pinned': {
    start: randomPoints(15, 3),
    end: randomPoints(15, 5),
    pins: [{ dancer: 2, t: 0.5, at: [400, 250] }],
    settings: { schedule: 'fixed', maxPasses: 200 },
  },
  'random group through a key formation, samba': {
    start: randomPoints(30, 13),
    end: randomPoints(30, 17),
    formations: [{ t: 0.4, at: randomPoints(30, 19) }],
  },
  // A stage ten radii across: the fits query the neighbour grid, not every dancer
  // (formation_neighbours.h); the dancers near its corners travel more than 3 radii, so their pull
  // is stiffened (anchored.h).
  'a crowd of 250 on the neighbour grid, shrunk and turned, samba': shrunkAndTurned(randomPoints(250, 23).map(([x, y]) => [2 * x, 3.3 * y])),
  // Two groups of 40 dancers 40 radii apart: more cells over the box than 4 n, so the grid hashes them.
  'two groups far apart on hashed cells, samba': shrunkAndTurned([
    ...randomPoints(40, 29).map(([x, y]) => [0.75 * x, 0.75 * y]),
    ...randomPoints(40, 31).map(([x, y]) => [6000 + 0.75 * x, 6000 + 0.75 * y]),
  ]),
};

describe('native and WebAssembly agree bit for bit', () => {
  for (const [name, choreography] of Object.entries(agreementCases)) {
    test(name, () => {
      const native = nativeSteady(choreography, name.replace(/[^a-z]+/g, '-'));
      const wasm = solver.solve(choreography);
      assert.equal(wasm.passes, native.passes);
      assert.deepEqual(bits(wasm.history), bits(native.history));
      assert.deepEqual(bits([wasm.error]), bits([native.error]));
      assert.deepEqual(bits(wasm.frames.flat(2)), bits(native.frames.flat(2)));
    });
  }
});

test('the random group kept apart is moved from its steadied paths, pairs that came close apart', () => {
  const kept = agreementCases['random group kept apart, samba'];
  const free = solver.solve({ ...kept, settings: { apart: false } }).frames;
  assert.notDeepEqual(solver.solve(kept).frames, free);
});

describe('results', () => {
  test('frame 0 is start and frame f + 1 is end, exactly', () => {
    const choreography = agreementCases['line to circle, samba'];
    const { frames } = solver.solve(choreography);
    assert.equal(frames.length, 32);
    assert.deepEqual(frames[0], choreography.start);
    assert.deepEqual(frames[31], choreography.end);
  });

  test('the error history falls on a group (the solver ran passes)', () => {
    const { passes, history, error } = solver.solve(agreementCases['line to circle, samba']);
    assert.ok(passes > 1);
    assert.equal(history.length, passes);
    // The error of the returned frames closes the history, below the first pass's.
    assert.equal(error, history[history.length - 1]);
    assert.ok(error < history[0]);
  });

  const degenerate = {
    'every dancer on one spot': { start: [[400, 250], [400, 250], [400, 250], [400, 250]], end: [[100, 100], [100, 100], [100, 100], [100, 100]] },
    'nobody moves': { start: ring(8, 400, 250, 100), end: ring(8, 400, 250, 100) },
    'a line to the same line reversed': {
      start: Array.from({ length: 10 }, (_, i) => [100 + 60 * i, 250]),
      end: Array.from({ length: 10 }, (_, i) => [640 - 60 * i, 250]),
    },
    'coordinates at the limit': { start: [[-1e7, -1e7], [1e7, 1e7], [0, 0]], end: [[1e7, -1e7], [-1e7, 1e7], [1, 1]] },
    'a tiny radius': { start: randomPoints(10, 13), end: randomPoints(10, 17), settings: { radius: 1e-6 } },
    'a huge radius': { start: randomPoints(10, 19), end: randomPoints(10, 23), settings: { radius: 1e8 } },
    'two dancers swap places, spiral': { start: [[100, 100], [200, 100]], end: [[200, 100], [100, 100]], settings: { motion: 'spiral' } },
    'three collinear dancers, sam': { start: [[0, 0], [1, 0], [2, 0]], end: [[0, 5], [1, 5], [2, 5]], settings: { motion: 'sam' } },
  };
  // Each is a valid piece (within every limit of the format), so each is solved, not refused.
  for (const [name, choreography] of Object.entries(degenerate)) {
    test(`solved, and no NaN comes out: ${name}`, () => {
      const result = solver.solveFlat(choreography);
      assert.equal(result.frames.length, 2 * choreography.start.length * ((choreography.settings?.frames ?? 30) + 2));
      assert.ok(result.frames.every(Number.isFinite));
      assert.ok(Array.from(result.history).every(Number.isFinite));
      assert.ok(Number.isFinite(result.error));
    });
  }

  // The largest distance of any dancer in any frame from where `expected(k, i)` puts it.
  const largestMiss = (choreography, expected) => {
    const { frames } = solver.solve(choreography);
    let worst = 0;
    frames.forEach((frame, k) => frame.forEach(([x, y], i) => {
      const [ex, ey] = expected(k / (frames.length - 1), i);
      worst = Math.max(worst, Math.hypot(x - ex, y - ey));
    }));
    return worst;
  };
  for (const motion of ['linear', 'lisama', 'samba']) {
    test(`the frames known exactly, ${motion}: nobody moves stays put; a group on one spot goes straight as one`, () => {
      const still = { ...degenerate['nobody moves'], settings: { motion } };
      assert.ok(largestMiss(still, (t, i) => still.start[i]) < 1e-12 * 400);
      // Four dancers on one spot, all ending on another: they stay together, each on the straight
      // line between the spots at constant speed (a translation of the one place they share).
      const spot = { ...degenerate['every dancer on one spot'], settings: { motion } };
      const [[sx, sy]] = spot.start, [[ex, ey]] = spot.end;
      assert.ok(largestMiss(spot, (t) => [sx + t * (ex - sx), sy + t * (ey - sy)]) < 1e-12 * 400);
    });
  }
});

const rejects = (run, pattern) => {
  assert.throws(run, (error) => {
    assert.ok(error instanceof SambaError, `not a SambaError: ${error}`);
    assert.ok(error instanceof Error);
    assert.match(error.message, pattern);
    return true;
  });
};

describe('errors cross as SambaError with the core message', () => {

  test('malformed JSON', () => rejects(() => solver.validate('{"start": [[1, 2]'), /malformed JSON/));
  test('a field the format does not have', () =>
    rejects(() => solver.validate('{"start": [[1, 2]], "end": [[3, 4]], "colour": 1}'), /unknown field "colour"/));
  test('start and end of different sizes', () => rejects(() => solver.validate('{"start": [[1, 2], [3, 4]], "end": [[3, 4]]}'), /end/));
  test('an overflowing number', () => rejects(() => solver.validate('{"start": [[1, 2]], "end": [[3, 1e999]]}'), /end\[0\]\[1\]: not a finite number/));
  test('a huge coordinate', () => rejects(() => solver.validate('{"start": [[1e300, 2]], "end": [[3, 4]]}'), /start\[0\]\[0\]/));
  test('too many dancers', () => {
    const points = JSON.stringify(Array.from({ length: 10001 }, () => [1, 2]));
    rejects(() => solver.validate(`{"start": ${points}, "end": ${points}}`), /10,?000|dancers/);
  });
  test('text over the size limit is refused before parsing', () =>
    rejects(() => solver.validate(`{"start": [[1, 2]], "end": [[3, 4]]}${' '.repeat(MAX_TEXT_BYTES)}`), new RegExp(`larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`)));
  // solve hands the choreography to the core's reader as JSON text, where NaN is written null.
  test('NaN handed to solve', () => rejects(() => solver.solve({ start: [[NaN, 0]], end: [[0, 0]] }), /^start\[0\]\[0\]: must be a number$/));
  test('a motion for another group size', () =>
    rejects(() => solver.solve({ start: [[0, 0], [1, 0], [2, 2]], end: [[0, 0], [1, 0], [2, 2]], settings: { motion: 'spiral' } }), /settings\.motion/));
  test('an unknown motion', () => rejects(() => solver.solve({ start: [[0, 0]], end: [[1, 1]], settings: { motion: 'tango' } }), /unknown motion "tango"/));
});

// The choreography that solve receives (the page's own state, after edits) goes through the same
// reader as a file: the very messages samba-choreo prints for the same input.
describe('solve reads its input with the core reader, as samba-choreo steady does', () => {
  const base = { start: [[0, 0], [100, 0], [200, 50]], end: [[50, 100], [150, 100], [250, 150]] };
  const refusals = {
    'frames 30.7': [{ ...base, settings: { frames: 30.7 } }, 'settings.frames: must be an integer'],
    'frames as a string': [{ ...base, settings: { frames: '30' } }, 'settings.frames: must be an integer'],
    'frames over the limit': [{ ...base, settings: { frames: 2001 } }, 'settings.frames: must be 1..2000'],
    'spread 2.5': [{ ...base, settings: { spread: 2.5 } }, 'settings.spread: must be an integer'],
    'maxPasses true': [{ ...base, settings: { maxPasses: true } }, 'settings.maxPasses: must be an integer'],
    'radius as a string': [{ ...base, settings: { radius: '150' } }, 'settings.radius: must be a number'],
    'a NaN pin dancer': [{ ...base, pins: [{ dancer: NaN, t: 0.5, at: [1, 2] }] }, 'pins[0].dancer: must be an integer'],
    'a huge pin dancer': [{ ...base, pins: [{ dancer: 1e300, t: 0.5, at: [1, 2] }] }, 'pins[0].dancer: no dancer 2147483647'],
    'a fractional pin dancer': [{ ...base, pins: [{ dancer: 1.5, t: 0.5, at: [1, 2] }] }, 'pins[0].dancer: must be an integer'],
    'a pin dancer as a string': [{ ...base, pins: [{ dancer: '1', t: 0.5, at: [1, 2] }] }, 'pins[0].dancer: must be an integer'],
    'an Infinity pin time': [{ ...base, pins: [{ dancer: 1, t: Infinity, at: [1, 2] }] }, 'pins[0].t: must be a number'],
    'a setting the format does not have': [{ ...base, settings: { frame: 30 } }, 'settings: unknown field "frame"'],
  };
  for (const [name, [choreography, message]] of Object.entries(refusals)) {
    test(name, () => {
      assert.throws(() => solver.solve(choreography), (error) => {
        assert.ok(error instanceof SambaError, `not a SambaError: ${error}`);
        assert.equal(error.message, message);
        return true;
      });
      // samba-choreo refuses the same file with the same message.
      const file = join(scratch, 'refused.json');
      writeFileSync(file, JSON.stringify(choreography));
      assert.throws(() => execFileSync(nativeTool, ['steady', file], { encoding: 'utf8', stdio: 'pipe' }), (error) => {
        assert.equal(error.status, 2);
        assert.equal(error.stderr, `samba-choreo: ${file}: ${message}\n`);
        return true;
      });
    });
  }

  test('a choreography that is not JSON text is refused by the module', () => {
    assert.equal(solver.module._solve(undefined).message, 'a choreography must be given as JSON text');
    assert.equal(solver.module._validate(42).message, 'a choreography must be given as JSON text');
  });

  test('text over 64 MiB is refused before it is copied into the module', () => {
    const grown = () => solver.module.HEAPU8.length;
    const before = grown();
    const huge = ' '.repeat(64 * 1024 * 1024 + 1);
    assert.equal(solver.module._solve(huge).message, 'input is over 64 MiB');
    assert.equal(solver.module._validate(huge).message, 'input is over 64 MiB');
    assert.equal(grown(), before);
  });

  test('over the limits, refused with the field named', () => {
    const many = Array.from({ length: 10001 }, (_, i) => [i, 0]);
    rejects(() => solver.solve({ start: many, end: many }), /^start: at most 10000 dancers$/);
    rejects(() => solver.validate(JSON.stringify({ start: [[0, 0]], end: [[1, 1]], pins: Array(10001).fill({}) })), /^pins: at most 10000 pins$/);
  });

  test('text that is not Unicode is refused, never read as other text', () => {
    // A lone surrogate is text JS can hold and UTF-8 cannot encode.
    const lone = '{"start": [[0, 0]], "end": [[0, 0]], "dancers": [{"name": "\ud800"}]}';
    rejects(() => solver.validate(lone), /^input: not Unicode text \(a lone UTF-16 surrogate\)$/);
    // JSON's own escape for one (JSON.stringify writes a lone surrogate so) is refused by the reader.
    rejects(() => solver.solve({ start: [[0, 0]], end: [[0, 0]], settings: { motion: '\udc00' } }), /surrogate U\+DC00\.\.U\+DFFF must follow/);
    rejects(() => solver.validate('{"start": [[0, 0]], "end": [[0, 0]], "dancers": [{"name": "\\ud800"}]}'), /malformed JSON at byte \d+: .*surrogate/);
  });
});

test('validate gives the cost of solving, as samba-choreo cost does', () => {
  const choreography = { start: randomPoints(40, 3), end: randomPoints(40, 5), pins: [{ dancer: 2, t: 0.52, at: [400, 250] }], settings: { frames: 60 } };
  const answer = solver.module._validate(JSON.stringify(choreography));
  assert.equal(answer.message, '');
  const file = join(scratch, 'cost.json');
  writeFileSync(file, JSON.stringify(choreography));
  const native = JSON.parse(execFileSync(nativeTool, ['cost', file], { encoding: 'utf8' }));
  assert.deepEqual({ ...answer.cost }, native);
  assert.equal(answer.cost.frames, solver.solve(choreography).frames.length);
});

test('validate returns the normalized choreography with the same number bits', () => {
  const tricky = [[0.1 + 0.2, 1 / 3], [Math.PI * 100, -2.5e-17], [5e-324, 123456.789e-3], [1e7, -9999999.999999998]];
  const { choreography } = solver.validate(JSON.stringify({ start: tricky, end: tricky.map(([x, y]) => [y, x]) }));
  assert.deepEqual(bits(choreography.start.flat()), bits(tricky.flat()));
  assert.deepEqual(bits(choreography.end.flat()), bits(tricky.map(([x, y]) => [y, x]).flat()));
  assert.deepEqual(choreography.links, [[0, 1], [1, 2], [2, 3]]);
  assert.equal(choreography.settings.radius, 150);
  assert.equal(choreography.dancers.length, 4);
});

test('the bench cases give the stored digest of the native bits (tests/data/solver-digest.json)', async () => {
  // FNV-1a over the same bytes, in the same order, as `samba-choreo bench digest`.
  let hash = 0xcbf29ce484222325n;
  const prime = 0x100000001b3n, mask = (1n << 64n) - 1n;
  const mix = (bytes) => {
    for (const byte of bytes) hash = ((hash ^ BigInt(byte)) * prime) & mask;
  };
  const doubles = (values) => new Uint8Array(Float64Array.from(values).buffer);
  for (const { name, json } of (await loadBenchCases()).benchCases()) {
    const answer = solver.module._solve(json);
    assert.equal(answer.message, '', name);
    mix(doubles(answer.frames));
    mix(doubles(answer.times));
    mix(doubles(answer.history));
    mix(doubles([answer.error]));
    mix(new Uint8Array(BigInt64Array.from([BigInt(answer.passes)]).buffer));
  }
  const stored = JSON.parse(readFileSync(join(root, 'tests/data/solver-digest.json'), 'utf8'));
  assert.equal(hash.toString(16).padStart(16, '0'), stored.digest);
});

test('assign gives the places samba-choreo assign gives, keeps the kept, and refuses bad input as a SambaError', () => {
  const count = 40;
  const piece = { start: Array.from({ length: count }, (_, i) => [20 * i, 300]), end: ring(count, 400, 200, 150), settings: { frames: 10 } };
  const file = join(scratch, 'assign.json');
  writeFileSync(file, JSON.stringify(piece));
  for (const kept of [[], [0, 17]]) {
    const args = kept.length ? ['assign', '--keep', kept.join(','), file] : ['assign', file];
    const native = JSON.parse(execFileSync(nativeTool, args, { encoding: 'utf8' }));
    const { choreography, travelBefore, travelAfter } = solver.assign(piece, kept);
    assert.deepEqual(bits(choreography.end.flat()), bits(native.end.flat()));
    for (const i of kept) assert.deepEqual(choreography.end[i], piece.end[i]);
    const travel = ({ start, end }) => start.reduce((sum, p, i) => sum + (p[0] - end[i][0]) ** 2 + (p[1] - end[i][1]) ** 2, 0);
    assert.ok(Math.abs(travelBefore - travel(piece)) <= 1e-9 * travelBefore);
    assert.ok(Math.abs(travelAfter - travel(choreography)) <= 1e-9 * travelBefore);
    assert.ok(travelAfter < travelBefore);
  }
  const refused = (kept, message) => assert.throws(() => solver.assign(piece, kept), (error) => error instanceof SambaError && error.message === message);
  refused([40], 'keep[0]: no dancer 40 (dancers are 0..39)');
  refused([1, 2.5], 'keep[1]: not a dancer index');
  refused([2 ** 40], 'keep[0]: not a dancer index');
  refused('0,1', 'keep: must be a list of dancer indices');
  assert.throws(() => solver.assign({ start: [[0, 0]], end: [] }), (error) => error instanceof SambaError && /end/.test(error.message));
});

// The module without threads (Node loads it; the page's worker loads the one with threads where it
// may, tests/web/threads.test.mjs) says so, and a solve asked for more threads runs on its one.
test('the module without threads solves on one whatever is asked, and refuses a bad count', () => {
  assert.equal(solver.threads, 1);
  const crowd = shrunkAndTurned(randomPoints(250, 23).map(([x, y]) => [2 * x, 3.3 * y]));
  const asked = solver.solveFlat(crowd, null, { threads: 4 });
  assert.equal(asked.threads, 1);
  assert.deepEqual(bits(asked.frames), bits(solver.solveFlat(crowd).frames));
  for (const threads of [-1, 1.5, '2'])
    assert.throws(() => solver.solveFlat(crowd, null, { threads }), (error) => error instanceof SambaError && /^threads: /.test(error.message));
});

// reserve (while the page reads a large piece, web/solver/solving.js): the memory is grown and
// freed, and the solve after it takes its memory from there, with the same bits.
test('memory reserved for a solve grows the module once, and the solve in it gives the same bits', async () => {
  const crowd = shrunkAndTurned(randomPoints(250, 23).map(([x, y]) => [2 * x, 3.3 * y]));
  const expected = solver.solveFlat(crowd);
  const fresh = await createSolver({ wasmBinary });
  const before = fresh.memoryBytes;
  const bytes = 64 * 1024 * 1024;
  fresh.reserve(bytes);
  const reserved = fresh.memoryBytes;
  // Grown to hold the block (the module's first 16 MiB held part of it).
  assert.ok(reserved > before && reserved >= bytes, `${before} to ${reserved}`);
  const result = fresh.solveFlat(crowd);
  assert.equal(fresh.memoryBytes, reserved, 'the solve grew nothing more');
  assert.deepEqual(bits(result.frames), bits(expected.frames));
  // More than the module may grow by: nothing happens.
  fresh.reserve(4 * 1024 * 1024 * 1024 - 1);
  assert.equal(fresh.memoryBytes, reserved);
});
