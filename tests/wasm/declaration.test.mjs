// SPDX-License-Identifier: MIT
// The typed declaration of the WebAssembly API (web/solver/samba.d.ts) against the module and
// samba.js as they run: the functions the module binds, each with the numbers of arguments of its
// overloads; what samba.js exports and what its solver holds; and the fields of every answer, on
// success and on refusal. A binding added, renamed or given another argument, or an answer given
// another field, fails here until the declaration says so.
//
// Needs build-scripts/build-wasm.sh (web/wasm/).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import * as samba from '../../web/solver/samba.js';

const declaration = readFileSync(new URL('../../web/solver/samba.d.ts', import.meta.url), 'utf8');
const solver = await samba.createSolver({ wasmBinary: readFileSync(new URL('../../web/wasm/samba-core.wasm', import.meta.url)) });
const module = solver.module;

// The members of a declared interface, its bases' included: name -> {optional, arities}, with
// arities the numbers of parameters of each of a method's overloads (none for a field).
function members(name) {
  const found = new RegExp(`^export interface ${name}(?: extends (\\w+))? \\{\\n([^]*?)^\\}`, 'mu').exec(declaration);
  assert.ok(found, `no interface ${name} in samba.d.ts`);
  const out = found[1] ? members(found[1]) : new Map();
  for (const line of found[2].split('\n')) {
    const member = /^ {2}(?:readonly )?(\w+)(\?)?(?:\(([^)]*)\))?:/u.exec(line);
    if (!member) continue;
    const [, key, optional, parameters] = member;
    const entry = out.get(key) ?? { optional: Boolean(optional), arities: [] };
    if (parameters !== undefined) entry.arities.push(parameters.trim() === '' ? 0 : parameters.split(',').length);
    out.set(key, entry);
  }
  return out;
}

// Holds `value`'s fields to interface `name`: none undeclared, every one not optional present.
function assertShape(value, name) {
  const declared = members(name);
  for (const key of Object.keys(value)) assert.ok(declared.has(key), `${name} has no field ${key}`);
  for (const [key, { optional }] of declared) if (!optional) assert.ok(key in value, `${name}.${key} missing`);
}

// Embind marks the functions it binds: argCount on one, overloadTable (by argument count) on several
// (where this Embind also keeps, under "undefined", the stand-in it bound before the first).
const bound = Object.keys(module).filter((key) => typeof module[key] === 'function' && ('argCount' in module[key] || 'overloadTable' in module[key]));
const arities = (fn) => ('overloadTable' in fn ? Object.keys(fn.overloadTable).map(Number).filter(Number.isInteger) : [fn.argCount]);

test('the module binds the functions samba.d.ts declares, each with the declared numbers of arguments', () => {
  const declared = members('SambaModule');
  assert.deepEqual([...bound].sort(), [...declared.keys()].sort());
  for (const key of bound) assert.deepEqual(arities(module[key]).sort(), [...declared.get(key).arities].sort(), key);
  assert.ok(!('_benchCases' in module) && !('_crowdCases' in module), 'the bench cases are not in the page’s module');
});

test('samba.js exports what samba.d.ts declares, and its solver holds what Solver declares', () => {
  const runtime = [...declaration.matchAll(/^export (?:const|class|function) (\w+)/gmu)].map((match) => match[1]);
  assert.deepEqual(Object.keys(samba).sort(), runtime.sort());
  const prototype = Object.getPrototypeOf(solver);
  const held = [...Object.keys(solver), ...Object.getOwnPropertyNames(prototype).filter((key) => key !== 'constructor')];
  assert.deepEqual(held.sort(), [...members('Solver').keys()].sort());
});

test('every answer has the fields samba.d.ts declares, on success and on refusal', () => {
  const piece = { start: [[0, 0], [40, 0], [80, 0]], end: [[80, 60], [40, 60], [0, 60]], settings: { frames: 4 } };
  const text = JSON.stringify(piece);
  const bad = JSON.stringify({ start: [[0, 0]], end: [] });

  const validated = module._validate(text);
  assert.equal(validated.message, '');
  assertShape(validated, 'ValidateAnswer');
  assertShape(validated.cost, 'SolveCost');
  assertShape(JSON.parse(validated.json), 'Choreography');
  assertShape(JSON.parse(validated.json).settings, 'Settings');

  const observed = [];
  for (const answer of [module._solve(text), module._solve(text, (pass, error) => observed.push([pass, error])), module._solve(text, null, 1)]) {
    assert.equal(answer.message, '');
    assertShape(answer, 'SolveAnswer');
    assert.ok(answer.frames instanceof Float64Array && answer.times instanceof Float64Array && answer.history instanceof Float64Array);
  }
  assert.ok(observed.length > 0, 'onPass called');

  const assigned = module._assign(text, [0]);
  assert.equal(assigned.message, '');
  assertShape(assigned, 'AssignAnswer');

  const flat = solver.solveFlat(piece);
  assertShape(flat, 'FlatResult');
  assertShape(samba.toResultFormat(flat), 'Result');
  const checked = module._check(text, flat.frames, flat.times);
  assert.equal(checked.message, '');
  assertShape(checked, 'CheckAnswer');
  const checks = JSON.parse(checked.json);
  assertShape(checks, 'Checks');
  assertShape(checks.fastest, 'SpeedWarning');
  assertShape(checks.largestAcceleration, 'AccelerationWarning');
  assertShape(checks.proof, 'SeparationProof');

  const rules = module._rules();
  assertShape(rules, 'Rules');
  assertShape(rules.limits, 'RuleLimits');
  assertShape(rules.defaultTiming, 'Timing');
  assertShape(rules.defaultLimits, 'Limits');

  for (const refused of [module._validate(bad), module._solve(bad), module._assign(bad, []), module._check(bad, flat.frames, flat.times)]) {
    assert.match(refused.message, /end/u);
    assertShape(refused, 'Answer');
  }
});
