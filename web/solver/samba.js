// SPDX-License-Identifier: MIT
// samba.js: the pleasant face of the WebAssembly solver (web/wasm/samba-core.js, built from
// src/wasm/bindings.cpp). Works in a page, in a Web Worker and in Node (there, pass the .wasm file's
// bytes as wasmBinary: this Emscripten's loader would otherwise try to fetch a file path). Its types
// and the module's: samba.d.ts.
//
//   const solver = await createSolver();
//   const { choreography } = solver.validate(text);   // throws SambaError with the core's message
//   solver.validateText(text)                          // the same, the choreography as JSON text
//   const result = solver.solve(choreography);         // {frames: [[[x, y], ...], ...], times?, passes, error, history}
//   solver.solveFlat(choreography, onPass)             // typed arrays; onPass(pass, error) after each pass
//   solver.solveFlatText(text, onPass)                 // the same, of the choreography's JSON text
//   solver.threads                                     // threads a large solve shares (createSolver's threads)
//   solver.memoryBytes                                 // the size of the module's memory now
//   solver.reserve(bytes)                              // memory mapped for a large solve to come
//   const { choreography: assigned } = solver.assign(choreography, [0, 4]);  // who goes where
//   solver.rules                                       // the core's defaults, motions and limits (rules.js)

// Untrusted text (a file, a link) larger than this is refused before it is parsed. A piece of 10,000
// dancers written with every digit of its doubles takes 1.1 MB for its start and end alone, about
// 0.4 MB more for each key formation; the core reads such a megabyte in about 0.6 s (in the worker).
export const MAX_TEXT_BYTES = 8 * 1024 * 1024;

// The most memory the module may grow to: Emscripten's limit for a growing memory (2 GiB).
export const MAX_MODULE_BYTES = 2 * 1024 * 1024 * 1024;
// Within this much of the limit, a failure of the module is its memory running out: where the
// memory is all taken, Embind's copy of a string into the module fails before the core can catch
// the failure and say so.
const NEARLY_FULL_BYTES = 64 * 1024 * 1024;

export class SambaError extends Error {
  constructor(message) {
    super(message);
    this.name = 'SambaError';
  }
}

// The module's memory could not grow for a solve: it stays at its largest, so whoever holds the
// module should drop it and start a fresh one (web/solver/worker.js does).
export class OutOfMemoryError extends SambaError {
  constructor(message) {
    super(message);
    this.name = 'OutOfMemoryError';
  }
}

// The name of a solver worker (web/solver/worker.js) that loads the module with threads where it
// can: the page's one for whole computations. Its others (first passes, reading files) run on one
// thread each, so that only one of them starts the module's pool of threads.
export const THREADED_WORKER_NAME = 'samba-solver-on-every-core';

// Whether the module with threads can run here (see createSolver).
export const canShareCores = () =>
  globalThis.crossOriginIsolated === true &&
  typeof globalThis.WorkerGlobalScope === 'function' &&
  (globalThis.navigator?.hardwareConcurrency ?? 1) > 1;

// threads: load the module whose passes share the cores (samba-core-threads.js) where it can run:
// in a worker (a page's own thread may not wait for the others) of a cross-origin isolated page (its
// memory is shared) on more than one core. Elsewhere, and in Node, the module without threads: the
// same bits on one thread. solver.threads tells how many a large solve uses.
export async function createSolver({ wasmBinary, threads = false } = {}) {
  const shared = threads && canShareCores();
  const { default: createSambaModule } = await (shared ? import('../wasm/samba-core-threads.js') : import('../wasm/samba-core.js'));
  const module = await createSambaModule(wasmBinary ? { wasmBinary } : {});
  return new Solver(module);
}

// The flat (f + 2) * n * 2 frames as f + 2 arrays of n [x, y] points.
export function framesToPoints(frames, n) {
  const count = n === 0 ? 0 : frames.length / (2 * n);
  const out = [];
  for (let k = 0; k < count; ++k) {
    const frame = [];
    for (let i = 0; i < n; ++i) frame.push([frames[2 * (k * n + i)], frames[2 * (k * n + i) + 1]]);
    out.push(frame);
  }
  return out;
}

// A frozen copy of a plain object tree.
function deepFreeze(value) {
  if (value && typeof value === 'object') Object.values(value).forEach(deepFreeze);
  return Object.freeze(value);
}

class Solver {
  constructor(module) {
    this.module = module;
    this.rules = deepFreeze(module._rules());
    this.threads = module._threads();
  }

  // Parses and checks a choreography file's text with the core's validator. Returns
  // {choreography, cost}: the normalized choreography (every default filled in) as a plain object,
  // and what solving it takes (src/core/solver/solve_cost.h: frames, bytes, pairsBeforePasses,
  // pairsPerPass, passCap).
  validate(text) {
    const { json, cost } = this.validateText(text);
    return { choreography: JSON.parse(json), cost };
  }

  // validate's answer with the choreography as the core's normalized JSON text: {json, cost}.
  validateText(text) {
    if (typeof text !== 'string') throw new SambaError('a choreography must be given as JSON text');
    if (new TextEncoder().encode(text).length > MAX_TEXT_BYTES)
      throw new SambaError(`the choreography is larger than ${MAX_TEXT_BYTES / 1024 / 1024} MiB`);
    const answer = this.module._validate(text);
    if (answer.message) throw new SambaError(answer.message);
    return { json: answer.json, cost: answer.cost };
  }

  // The size of the module's WebAssembly memory in bytes (it grows, never shrinks). The module with
  // threads exports its memory: a pool thread may grow it, and the length of this thread's view of a
  // shared buffer stays as it was until Emscripten's glue next refreshes the views.
  get memoryBytes() {
    return (this.module.wasmMemory ?? this.module.HEAPU8).buffer.byteLength;
  }

  // Grows the module's memory by `bytes` (where it can) and writes a byte of every 4 KiB of it, then
  // frees it for the solve's own allocations to take: a large solve to come then writes into memory
  // the system has already mapped (10,000 dancers' solve writes 168 MB, whose first writes took
  // about 0.4 s of it). Nothing else changes.
  reserve(bytes) {
    const at = this.module._malloc(bytes);
    if (at === 0) return;
    // The view of the memory as it is now (the module's own may be of the memory before it grew).
    const memory = new Uint8Array((this.module.wasmMemory ?? this.module.HEAPU8).buffer);
    for (let i = 0; i < bytes; i += 4096) memory[at + i] = 0;
    this.module._free(at);
  }

  // The choreography with the places of its end and of every key formation given to the dancers so
  // that the total squared travel from held formation to held formation is the least; the dancers
  // of `kept` (indices) and every pinned dancer keep their own places
  // (src/core/tools/assignment.h). Returns {choreography (as a file: every default filled in),
  // travelBefore, travelAfter}. Throws SambaError naming the field: keep[1]: no dancer 9 (dancers
  // are 0..4).
  assign(choreography, kept = []) {
    if (!Array.isArray(kept)) throw new SambaError('keep: must be a list of dancer indices');
    const bad = kept.findIndex((k) => !Number.isInteger(k) || Math.abs(k) >= 2 ** 31);
    if (bad >= 0) throw new SambaError(`keep[${bad}]: not a dancer index`);
    const answer = this.module._assign(JSON.stringify(choreography), kept);
    if (answer.message) throw new SambaError(answer.message);
    return { choreography: JSON.parse(answer.json), travelBefore: answer.travelBefore, travelAfter: answer.travelAfter };
  }

  // The choreography's frames with flat typed arrays: {n, frames: Float64Array, passes, error,
  // history: Float64Array, times?: Float64Array (each frame's time, when the solver gives them),
  // threads (how many shared the passes)}.
  // onPass(pass, error), when given, is called after each SAMBA pass while the solve runs. Throws
  // SambaError when the core rejects the input or (never expected) a coordinate comes out
  // non-finite, so no NaN reaches a drawing; OutOfMemoryError when the module's memory ran out.
  // threads: how many share the passes (at most solver.threads; 0 or none: as the core chooses).
  solveFlat(choreography, onPass, options) {
    // As JSON text, so that the core's one reader checks it, with the messages samba-choreo gives.
    return this.solveFlatText(JSON.stringify(choreography), onPass, options);
  }

  // solveFlat of a choreography's JSON text (a worker is sent the text: a crowd's text crosses to it
  // faster than the object it writes).
  solveFlatText(text, onPass, { threads = 0 } = {}) {
    if (!Number.isInteger(threads) || threads < 0) throw new SambaError('threads: must be a whole number, 0 or more');
    let answer;
    try {
      answer = this.module._solve(text, onPass ?? null, threads);
    } catch (error) {
      if (this.memoryBytes > MAX_MODULE_BYTES - NEARLY_FULL_BYTES) throw new OutOfMemoryError('the solver ran out of memory');
      throw error;
    }
    if (answer.outOfMemory) throw new OutOfMemoryError(answer.message);
    if (answer.message) throw new SambaError(answer.message);
    const n = answer.dancers;
    if (!answer.frames.every(Number.isFinite)) throw new SambaError('the solver produced a non-finite coordinate');
    const out = { n, frames: answer.frames, passes: answer.passes, error: answer.error, history: answer.history, threads: answer.threads };
    // The solver gives each frame's time when pins or key formations fall between evenly spaced
    // frames; without `times` frame k is at k / (f + 1).
    if (answer.times !== undefined && answer.times !== null) {
      const times = Float64Array.from(answer.times);
      const frameCount = n === 0 ? 0 : answer.frames.length / (2 * n);
      const increasing = times.every((time, k) => Number.isFinite(time) && (k === 0 ? time === 0 : time > times[k - 1]));
      if (times.length !== frameCount || !increasing || times.at(-1) !== 1)
        throw new SambaError('the solver produced frame times that do not increase from 0 to 1');
      out.times = times;
    }
    return out;
  }

  // The spacing, speed and acceleration checks (src/core/tools/checks.h) and the separation proof
  // (src/core/tools/proof.h) of a result of solveFlat for this choreography: {limits, units,
  // spacing: [{dancers, distance, t, seconds, count}], speed: [{dancer, speed, perCount, t, seconds,
  // count}], fastest, acceleration: [{dancer, acceleration, t, seconds, count}],
  // largestAcceleration, offStage, proof: {limit, kept, margin, closest, straight, forbidding}}, as
  // `samba-choreo check` prints them.
  check(choreography, { frames, times }) {
    const count = frames.length / (2 * choreography.start.length);
    const frameTimes = times ?? Float64Array.from({ length: count }, (_, k) => k / (count - 1));
    const answer = this.module._check(JSON.stringify(choreography), frames, frameTimes);
    if (answer.message) throw new SambaError(answer.message);
    return JSON.parse(answer.json);
  }

  // The result in the file format's result shape: frames as f + 2 arrays of n [x, y] points.
  solve(choreography) {
    return toResultFormat(this.solveFlat(choreography));
  }
}

export function toResultFormat({ n, frames, passes, error, history, times }) {
  return { frames: framesToPoints(frames, n), ...(times ? { times: Array.from(times) } : {}), passes, error, history: Array.from(history) };
}
