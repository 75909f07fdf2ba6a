// SPDX-License-Identifier: MIT
// proof.js: the proof line of the dance drawn, in words (the core's separation proof,
// src/core/tools/proof.h, as `samba-choreo check` prints it): whether every pair stays at least the
// spacing limit apart all dance long and by how much, the closest pair, the straight lines' closest
// approach beside it, and the places held closer than the limit that forbid it. The line is a list
// of parts: {text} and {text, pick}, pick {dancers, distance, t} a pair to show (the page makes it a
// button that shows that time with those dancers selected). Names are the user's: the page puts
// every part in as text.
import { dancerName } from '../piece/dancers.js';
import { timeLabel } from '../piece/timing.js';

// Two decimals, or two significant digits below a centimetre (a margin of 3 mm is not 0.00 m).
const metres = (distance) => `${distance === 0 || Math.abs(distance) >= 0.01 ? distance.toFixed(2) : distance.toPrecision(2)} m`;

const samePair = (p, q) => p.dancers[0] === q.dancers[0] && p.dancers[1] === q.dancers[1];

const pairNames = (choreography, [a, b]) => `${dancerName(choreography, a)} and ${dancerName(choreography, b)}`;

// Where a held pair is held: "at the start", "in key formation 2 (3-1 · 4.0 s)", ...
function heldWords(choreography, held) {
  if (held.held === 'start') return 'at the start';
  if (held.held === 'end') return 'at the end';
  if (held.held === 'formation') return `in key formation ${held.formation + 1} (${timeLabel(choreography, held.t)})`;
  return `by their pins at ${timeLabel(choreography, held.t)}`;
}

// proof: the checks' `proof`; forbiddingTotal: how many held pairs there are (the list may be cut);
// straightDrawn: whether the paths drawn are the straight lines themselves; steadied: then the
// steadied paths' closest pair of the same piece, where known, to show beside them.
export function proofParts(choreography, proof, { forbiddingTotal = proof.forbidding.length, straightDrawn = false, steadied = null } = {}) {
  const { closest, straight, limit } = proof;
  if (!closest) return [{ text: 'One dancer: no pair to keep apart.' }];
  const pair = (entry, where) => ({
    text: `${pairNames(choreography, entry.dancers)}: ${metres(entry.distance)} apart ${where}`,
    pick: { dancers: entry.dancers, distance: entry.distance, t: entry.t },
  });
  const parts = [
    {
      text: proof.kept
        ? `Apart: every pair at least ${limit} m apart all dance long, by ${metres(proof.margin)}. Closest: `
        : `Not apart: ${metres(-proof.margin)} under the ${limit} m limit. Closest: `,
    },
    pair(closest, `at ${timeLabel(choreography, closest.t)}`),
  ];
  // The other paths' closest approach, its pair named where it is another.
  const beside = (other) => `${metres(other.distance)}${samePair(other, closest) ? '' : `, ${pairNames(choreography, other.dancers)}`}`;
  if (!straightDrawn) parts.push({ text: ` Straight lines: ${beside(straight)}.` });
  else if (steadied) parts.push({ text: ` These are the straight lines; steadied: ${beside(steadied)}.` });
  else parts.push({ text: ' These are the straight lines: choose Steadied to compare.' });
  if (proof.forbidding.length > 0) {
    const [first] = proof.forbidding;
    parts.push({ text: ' The places held forbid it: ' });
    parts.push(pair(first, heldWords(choreography, first)));
    const more = forbiddingTotal - 1;
    if (more > 0) parts.push({ text: ` And ${more} more ${more === 1 ? 'pair' : 'pairs'}.` });
  }
  return parts;
}
