// SPDX-License-Identifier: MIT
// rules.js: what the core allows, read from the WebAssembly module (src/wasm/bindings.cpp, `_rules`)
// so the page restates none of it: the default settings, the motions and how many dancers each
// moves, the solvers, the schedules and the limits of validation.h. installRules(solver.rules) runs
// once, before anything asks for them:
//   {defaults: {motion, frames, radius, solver, spread, schedule, step, maxPasses, tolerance},
//    motions: [{name, dancers}]  (dancers: 0 for a motion of any group, else the exact count),
//    solvers: [name, ...], schedules: [name, ...],
//    limits: {maxDancers, maxCoordinate, maxFrames, maxFormations, maxPins, maxLinks, maxSpread,
//             maxPasses, minRadius, maxRadius, maxInputBytes, minTempo, maxTempo, maxCounts,
//             minStageSize, maxStageSize, minStageScale, maxStageScale, maxCorner, maxOffset,
//             maxAudioNameBytes, maxSpacing, maxSpeed, maxAcceleration, maxTitleCharacters,
//             maxNameCharacters},
//    defaultTiming: {tempo, counts, offset, audio}, defaultLimits: {spacing, speed, acceleration}}

import { SambaError } from './samba.js';

let installed = null;

export function installRules(rules) {
  installed = rules;
}

export function rules() {
  if (!installed) throw new Error('the core’s rules are not installed yet (installRules)');
  return installed;
}

const COUNT_WORDS = ['no', 'one', 'two', 'three', 'four'];

// "" when `motion` can move n dancers, else why not, in words.
export function motionProblem(motion, n) {
  const needed = rules().motions.find((entry) => entry.name === motion)?.dancers ?? 0;
  if (needed === 0 || needed === n) return '';
  return `${motion} moves exactly ${COUNT_WORDS[needed] ?? needed} dancers`;
}

// What the core says of one field ("" when it takes it), without the field's path: `fields` are
// checked on a piece of one dancer, so that a crowd is not read again for a title or a name.
export function fieldProblem(core, fields, path) {
  try {
    core.validate(JSON.stringify({ start: [[0, 0]], end: [[0, 0]], ...fields }));
    return '';
  } catch (error) {
    if (!(error instanceof SambaError)) throw error;
    return error.message.startsWith(`${path}: `) ? error.message.slice(path.length + 2) : error.message;
  }
}

// The core's word on a title, and on a dancer's name.
export const titleProblem = (core, title) => fieldProblem(core, { title }, 'title');
export const nameProblem = (core, name) => fieldProblem(core, { dancers: [{ name }] }, 'dancers[0].name');
