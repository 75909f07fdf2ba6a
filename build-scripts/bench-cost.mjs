// SPDX-License-Identifier: MIT
// bench-cost.mjs: what `samba-choreo cost` foretells against what `samba-choreo steady` then takes:
// the time per dancer pair weighed (from runs whose pair count is exact: lisama, and samba with a
// fixed spread of 2 and no stop before its pass cap) and the peak memory of the whole tool.
//
//   node build-scripts/bench-cost.mjs [path/to/samba-choreo]   (default build/native/samba-choreo)
//
// Random dances (a fixed linear congruential sequence) on a 400 x 400 stage, radius 150; each
// case's time is the median wall time of 3 runs of the tool (reading, solving, writing the result).
// Prints one JSON line per case, then a Markdown table.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../', import.meta.url));
const tool = process.argv[2] ?? `${root}build/native/samba-choreo`;
const RUNS = 3;

function randomPoints(count, seed) {
  let state = seed;
  const next = () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return (400 * state) / 2147483648;
  };
  return Array.from({ length: count }, () => [next(), next()]);
}

const exactPasses = { motion: 'samba', schedule: 'fixed', spread: 2, tolerance: 0 };
const cases = [
  { dancers: 300, frames: 30, settings: { motion: 'lisama' } },
  { dancers: 1000, frames: 30, settings: { motion: 'lisama' } },
  { dancers: 3000, frames: 10, settings: { motion: 'lisama' } },
  { dancers: 300, frames: 30, settings: { ...exactPasses, maxPasses: 11 } },
  { dancers: 1000, frames: 30, settings: { ...exactPasses, maxPasses: 6 } },
  { dancers: 1000, frames: 400, settings: { motion: 'lisama' } },
];

const scratch = mkdtempSync(join(tmpdir(), 'samba-bench-cost-'));
const rows = [];
try {
  for (const { dancers, frames, settings } of cases) {
    const file = join(scratch, 'dance.json');
    writeFileSync(file, JSON.stringify({ start: randomPoints(dancers, 7), end: randomPoints(dancers, 11), settings: { frames, ...settings } }));
    const cost = JSON.parse(execFileSync(tool, ['cost', file], { encoding: 'utf8' }));
    const seconds = [];
    let peakKiB = 0;
    let passes = 0;
    for (let run = 0; run < RUNS; ++run) {
      const began = process.hrtime.bigint();
      // GNU time prints the tool's peak resident memory (KiB) on standard error.
      const run = spawnSync('/usr/bin/time', ['-f', '%M', tool, 'steady', file], { encoding: 'utf8', maxBuffer: 1 << 30 });
      seconds.push(Number(process.hrtime.bigint() - began) / 1e9);
      if (run.status !== 0) throw new Error(`samba-choreo steady failed: ${run.stderr}`);
      passes = JSON.parse(run.stdout).passes;
      peakKiB = Math.max(peakKiB, Number(run.stderr.trim()));
    }
    seconds.sort((a, b) => a - b);
    const median = seconds[Math.floor(RUNS / 2)];
    const pairs = cost.pairsBeforePasses + Math.max(passes - 1, 0) * cost.pairsPerPass;
    const row = {
      motion: settings.motion,
      dancers,
      frames,
      passes,
      pairs,
      seconds: Number(median.toFixed(3)),
      nsPerPair: Number(((median * 1e9) / pairs).toFixed(2)),
      estimatedMiB: Number((cost.bytes / 2 ** 20).toFixed(1)),
      peakMiB: Number((peakKiB / 1024).toFixed(1)),
    };
    rows.push(row);
    console.log(JSON.stringify(row));
  }
} finally {
  rmSync(scratch, { recursive: true, force: true });
}

console.log('\n| motion | dancers | frames | passes | pairs weighed | s (median) | ns per pair | solver MiB (estimate) | tool peak MiB |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows)
  console.log(`| ${r.motion} | ${r.dancers} | ${r.frames} | ${r.passes} | ${r.pairs.toExponential(2)} | ${r.seconds} | ${r.nsPerPair} | ${r.estimatedMiB} | ${r.peakMiB} |`);
