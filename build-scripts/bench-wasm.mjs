// SPDX-License-Identifier: MIT
// bench-wasm.mjs: times the WebAssembly solver on the cases of `samba-choreo bench` (the same
// generator, src/samples/samples.cpp, made into the bench module, bench-cases.mjs) and compares with
// the native tool.
//
//   node build-scripts/bench-wasm.mjs [path/to/samba-choreo]   (default build/native/samba-choreo)
//   node build-scripts/bench-wasm.mjs crowds [path/to/samba-choreo]
//   node build-scripts/bench-wasm.mjs files FILE...
//   node build-scripts/bench-wasm.mjs passes [path/to/samba-choreo]
//
// Each case is timed like the native bench: the median wall time of one _solve call (the JSON text
// read by the core, then solved to convergence), over at least 5 runs and about 0.5 s. Prints one
// JSON line per case, then a Markdown table with the WebAssembly-to-native ratio when the native
// tool is there. With `crowds`: the crowd cases of `samba-choreo bench crowds` (250 to 10,000
// dancers at a constant density, src/samples/samples.h), each solved once (they take seconds), beside
// the native tool's one-thread figures; then the random crowds of up to 2000 dancers after the
// assignment of end places (`solver.assign`), as the app's "Assign end places" leaves them, beside
// the native tool's `bench assign`. With `files`: each choreography file given, timed as the cases
// are (for a crowd at another size or seed, write it with `samba-choreo bench crowd K N S --write`
// and compare with `samba-choreo bench crowd K N S 1`). With `passes`: the cost of a pass on the
// crowd cases apart from a solve's setup, as `samba-choreo bench passes` measures it (each case
// capped at 2 and at 8 passes with a tolerance of 0, median of five runs of each, the difference
// over 6), beside it.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { createSolver } from '../web/solver/samba.js';
import { loadBenchCases } from './bench-cases.mjs';

const MIN_RUNS = 5;
const MIN_MILLISECONDS_PER_CASE = 500;

const root = fileURLToPath(new URL('../', import.meta.url));
const crowds = process.argv[2] === 'crowds';
const passCost = process.argv[2] === 'passes';
const files = process.argv[2] === 'files' ? process.argv.slice(3) : null;
const nativeTool = process.argv[crowds || passCost ? 3 : 2] ?? `${root}build/native/samba-choreo`;
const solver = await createSolver({ wasmBinary: readFileSync(`${root}web/wasm/samba-core.wasm`) });
const { benchCases, crowdCases } = await loadBenchCases();

const runNative = (args) => execFileSync(nativeTool, args, { encoding: 'utf8' }).trim().split('\n').map((text) => JSON.parse(text));
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

if (passCost) {
  const nativeLines = existsSync(nativeTool) ? runNative(['bench', 'passes']) : [];
  console.log('| case | dancers | native ms per pass | wasm ms per pass | wasm / native |');
  console.log('| --- | ---: | ---: | ---: | ---: |');
  // The module's first solves run while its hot code is still being compiled (the first case's pass
  // came out negative): a larger crowd solved once, untimed, first.
  const cases = crowdCases();
  solver.module._solve(cases.find(({ json }) => JSON.parse(json).start.length === 1000).json);
  cases.forEach(({ name, json }, k) => {
    const choreography = JSON.parse(json);
    // The median time of the case capped at `passes`, and the passes it took, as bench passes takes
    // them: with a tolerance of 0, so that none converges first (and skips its last pass's fits).
    const capped = (passes) => {
      const settings = { ...choreography.settings, maxPasses: passes, tolerance: 0 };
      const text = JSON.stringify({ ...choreography, settings });
      const milliseconds = [];
      let answer;
      for (let run = 0; run < MIN_RUNS; ++run) {
        const began = performance.now();
        answer = solver.module._solve(text);
        milliseconds.push(performance.now() - began);
        if (answer.message) throw new Error(`${name}: ${answer.message}`);
      }
      return { ms: median(milliseconds), passes: answer.passes };
    };
    const fewer = capped(2), more = capped(8);
    const perPass = (more.ms - fewer.ms) / Math.max(more.passes - fewer.passes, 1);
    const native = nativeLines[k];
    const dancers = choreography.start.length;
    const nativeText = native ? native.msPerPass.toFixed(2) : '';
    const ratio = native ? (perPass / native.msPerPass).toFixed(2) : '';
    console.log(`| ${name} | ${dancers} | ${nativeText} | ${perPass.toFixed(2)} | ${ratio} |`);
  });
  process.exit(0);
}

const wasmLines = [];
const cases = files ? files.map((file) => ({ name: file, json: readFileSync(file, 'utf8') }))
  : crowds ? crowdCases() : benchCases();
for (const { name, json } of cases) {
  const { choreography } = solver.validate(json);
  const milliseconds = [];
  let answer;
  while (milliseconds.length < (crowds ? 1 : MIN_RUNS) || milliseconds.reduce((a, b) => a + b, 0) < (crowds ? 0 : MIN_MILLISECONDS_PER_CASE)) {
    const began = performance.now();
    answer = solver.module._solve(json);
    milliseconds.push(performance.now() - began);
  }
  if (answer.message) throw new Error(`${name}: ${answer.message}`);
  const ms = median(milliseconds);
  const line = {
    case: name,
    dancers: choreography.start.length,
    frames: choreography.settings.frames,
    passes: answer.passes,
    error: answer.error,
    ms: Number(ms.toFixed(3)),
    msPerPass: Number((ms / Math.max(answer.passes, 1)).toFixed(5)),
    runs: milliseconds.length,
  };
  wasmLines.push(line);
  console.log(JSON.stringify(line));
}

const assignedLines = [];
if (crowds) {
  for (const { name, json } of crowdCases()) {
    const { choreography } = solver.validate(json);
    if (name !== 'crowd-random' || choreography.start.length > 2000) continue;
    const assignedJson = JSON.stringify(solver.assign(choreography).choreography);
    const began = performance.now();
    const answer = solver.module._solve(assignedJson);
    const ms = performance.now() - began;
    if (answer.message) throw new Error(`${name} assigned: ${answer.message}`);
    const line = { case: `${name} assigned`, dancers: choreography.start.length, passes: answer.passes, ms: Number(ms.toFixed(3)) };
    assignedLines.push(line);
    console.log(JSON.stringify(line));
  }
}

// Given files have no native bench lines to set beside them.
if (!files && existsSync(nativeTool)) {
  const nativeLines = runNative(crowds ? ['bench', 'crowds', '1'] : ['bench']);
  console.log('\n| case | dancers | passes (wasm / native) | native ms | wasm ms | wasm / native |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
  wasmLines.forEach((wasm, k) => {
    const native = nativeLines[k];
    const passes = wasm.passes === native.passes ? `${wasm.passes}` : `${wasm.passes} / ${native.passes}`;
    console.log(`| ${wasm.case} | ${wasm.dancers} | ${passes} | ${native.ms.toFixed(2)} | ${wasm.ms.toFixed(2)} | ${(wasm.ms / native.ms).toFixed(2)} |`);
  });
  if (crowds) {
    const nativeAssigned = runNative(['bench', 'assign']).filter((line) => line.case === 'crowd-random');
    assignedLines.forEach((wasm, k) => {
      const native = nativeAssigned[k];
      const passes = wasm.passes === native.assignedPasses ? `${wasm.passes}` : `${wasm.passes} / ${native.assignedPasses}`;
      console.log(`| ${wasm.case} | ${wasm.dancers} | ${passes} | ${native.assignedSolveMs.toFixed(2)} | ${wasm.ms.toFixed(2)} | ${(wasm.ms / native.assignedSolveMs).toFixed(2)} |`);
    });
  }
} else if (!files) {
  console.log(`(no native tool at ${nativeTool}: build it to print the ratio)`);
}
