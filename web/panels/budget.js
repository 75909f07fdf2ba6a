// SPDX-License-Identifier: MIT
// budget.js: whether a piece from a link or a file can be solved in this page, judged from what the
// core says solving it takes (the cost of src/core/solver/solve_cost.h, from the validator) before
// any of it is allocated. A piece that needs more memory than the solver's module can have is
// refused; one over the page's budget of memory or time is opened only when the user confirms it
// (and its computation then shows its progress and can be cancelled); any other opens at once.
import { MAX_MODULE_BYTES } from '../solver/samba.js';

// Over either, the user is asked first.
export const MEMORY_BUDGET_BYTES = 256 * 1024 * 1024;
export const TIME_BUDGET_SECONDS = 5;
// A pair of dancers weighed by the kernel costs 8 to 22 ns natively on a busy 2-core machine
// (solve_cost.h), WebAssembly about 1.4 times that: 30 ns is the slow end.
const SECONDS_PER_PAIR = 30e-9;
// SAMBA's passes are capped by the piece (up to 100,000) but stop far sooner: 20 passes is the slow
// end of the bench and random cases (docs/history.md).
const TYPICAL_PASSES = 20;
const POINT_BYTES = 16;

const mebibytes = (bytes) => `${Math.ceil(bytes / (1024 * 1024)).toLocaleString('en')} MiB`;

// cost: {frames, bytes, pairsBeforePasses, pairsPerPass, passCap}; n: the piece's dancers. Returns
// {verdict: 'fits' | 'confirm' | 'refuse', bytes, seconds, reason}; reason is written only for a
// piece refused or to confirm: the first number written in the user's way takes the page's thread
// tens of milliseconds (the browser loads its rules of numbers), which opening a piece that fits
// need not spend.
export function judgeCost(cost, n) {
  // The module hands the frames over as one flat copy, and the worker's answer is one more.
  const bytes = cost.bytes + 2 * cost.frames * n * POINT_BYTES;
  const seconds = (cost.pairsBeforePasses + Math.min(cost.passCap, TYPICAL_PASSES) * cost.pairsPerPass) * SECONDS_PER_PAIR;
  const needs = () => `solving it takes about ${mebibytes(bytes)} of memory and ${seconds < 1 ? 'under a second' : `${Math.round(seconds).toLocaleString('en')} s`}`;
  if (bytes > MAX_MODULE_BYTES) return { verdict: 'refuse', bytes, seconds, reason: `${needs()}, more memory than the solver can have (${mebibytes(MAX_MODULE_BYTES)})` };
  if (bytes > MEMORY_BUDGET_BYTES || seconds > TIME_BUDGET_SECONDS) return { verdict: 'confirm', bytes, seconds, reason: needs() };
  return { verdict: 'fits', bytes, seconds, reason: '' };
}
