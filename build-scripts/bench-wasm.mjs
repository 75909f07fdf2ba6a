// bench-wasm.mjs: times the WebAssembly solver on the cases of `samba-choreo bench` (the same
// generator, src/samples/samples.cpp, is built into the module) and compares with the native tool.
//
//   node build-scripts/bench-wasm.mjs [path/to/samba-choreo]   (default build/native/samba-choreo)
//   node build-scripts/bench-wasm.mjs crowds [path/to/samba-choreo]
//   node build-scripts/bench-wasm.mjs files FILE...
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
// and compare with `samba-choreo bench crowd K N S 1`).
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { createSolver } from '../web/samba.js';

const MIN_RUNS = 5;
const MIN_MILLISECONDS_PER_CASE = 500;

const root = fileURLToPath(new URL('../', import.meta.url));
const crowds = process.argv[2] === 'crowds';
const files = process.argv[2] === 'files' ? process.argv.slice(3) : null;
const nativeTool = process.argv[crowds ? 3 : 2] ?? `${root}build/native/samba-choreo`;
const solver = await createSolver({ wasmBinary: readFileSync(`${root}web/wasm/samba-core.wasm`) });

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
};

const wasmLines = [];
const cases = files ? files.map((file) => ({ name: file, json: readFileSync(file, 'utf8') }))
  : crowds ? solver.module._crowdCases() : solver.module._benchCases();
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
  for (const { name, json } of solver.module._crowdCases()) {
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

const runNative = (args) => execFileSync(nativeTool, args, { encoding: 'utf8' }).trim().split('\n').map((text) => JSON.parse(text));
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
