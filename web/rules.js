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
//             minStageSize, maxStageSize, maxOffset, maxSpacing, maxSpeed, maxAcceleration, maxTitleCharacters},
//    defaultTiming: {tempo, counts, offset, audio}, defaultLimits: {spacing, speed, acceleration}}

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
