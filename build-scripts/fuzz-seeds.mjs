// SPDX-License-Identifier: MIT
// fuzz-seeds.mjs: writes the seed inputs of the fuzz targets that are made from the web examples
// (web/piece/examples.js), so they follow the examples as they change:
//   OUT/examples/ID.json  each example as the page holds it and a link carries it (JSON text)
//   OUT/results/ID.json   its steadied result, a few frames, written by samba-choreo steady
//
//   node build-scripts/fuzz-seeds.mjs path/to/samba-choreo OUT
//
// The examples take the core's defaults from the WebAssembly module, as the page does (needs
// build-scripts/build-wasm.sh).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

import { EXAMPLES } from '../web/piece/examples.js';
import { installRules } from '../web/solver/rules.js';
import { createSolver } from '../web/solver/samba.js';

const wasmBinary = readFileSync(new URL('../web/wasm/samba-core.wasm', import.meta.url));
installRules((await createSolver({ wasmBinary })).rules);

const [tool, out] = process.argv.slice(2);
if (!tool || !out) throw new Error('usage: node build-scripts/fuzz-seeds.mjs path/to/samba-choreo OUT');
mkdirSync(join(out, 'examples'), { recursive: true });
mkdirSync(join(out, 'results'), { recursive: true });

for (const { id, make } of EXAMPLES) {
  const choreography = make();
  writeFileSync(join(out, 'examples', `${id}.json`), JSON.stringify(choreography));
  // Few frames and passes: a seed longer than the fuzzers' largest input would be cut short.
  const small = { ...choreography, settings: { ...choreography.settings, frames: 4, maxPasses: 20 } };
  const result = execFileSync(tool, ['steady', '-'], { input: JSON.stringify(small), encoding: 'utf8' });
  writeFileSync(join(out, 'results', `${id}.json`), result.trim());
}
