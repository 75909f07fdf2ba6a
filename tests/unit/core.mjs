// SPDX-License-Identifier: MIT
// core.mjs: the WebAssembly core for the unit tests of the page's pure modules: its validator (an
// oracle: every piece an edit makes must pass it) and its rules, installed as the page installs them.
// Needs build-scripts/build-wasm.sh (web/wasm/).
import { readFileSync } from 'node:fs';

import { installRules } from '../../web/solver/rules.js';
import { createSolver } from '../../web/solver/samba.js';

const wasmBinary = readFileSync(new URL('../../web/wasm/samba-core.wasm', import.meta.url));

export const solver = await createSolver({ wasmBinary });
installRules(solver.rules);

// "" when the core's validator takes the choreography, else its message.
export function coreProblem(choreography) {
  try {
    solver.validate(JSON.stringify(choreography));
    return '';
  } catch (error) {
    return error.message;
  }
}

// A fixed pseudo-random sequence in [0, 1) (a linear congruential generator), the same in every run.
export function random(seed) {
  let state = seed;
  return () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
}
