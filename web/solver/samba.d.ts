// SPDX-License-Identifier: MIT
// samba.d.ts: the types of samba.js and of the WebAssembly module under it (web/wasm/samba-core.js
// and samba-core-threads.js, bound by src/wasm/bindings.cpp). A choreography is the file format's
// JSON (README.md, "File format"); every number is a double. tests/wasm/declaration.test.mjs holds
// this file to the module: the same bound names with the same numbers of arguments, and the same
// fields in what they return.

/** A choreography as the file format writes it (only start and end are required). */
export interface Choreography {
  format?: 'samba';
  version?: number;
  title?: string;
  start: [number, number][];
  end: [number, number][];
  dancers?: { name?: string; color?: string; straight?: boolean }[];
  links?: [number, number][];
  pins?: { dancer: number; t: number; at: [number, number] }[];
  formations?: { t: number; at: [number, number][] }[];
  settings?: Partial<Settings>;
  stage?: Partial<Stage>;
  timing?: Partial<Timing>;
  limits?: Partial<Limits>;
}

export interface Settings {
  motion: string;
  frames: number;
  radius: number;
  solver: string;
  apart: boolean;
  spread: number;
  schedule: string;
  step: number;
  maxPasses: number;
  tolerance: number;
}

export interface Stage {
  width: number;
  depth: number;
  unit: 'm' | 'ft';
  audience: 'bottom' | 'top' | 'left' | 'right' | 'none';
  scale: number;
  corner: [number, number];
  hashes: 'college' | 'high-school' | 'pro';
}

export interface Timing {
  tempo: number;
  counts: number;
  offset: number;
  audio: string;
}

export interface Limits {
  spacing: number;
  speed: number;
  acceleration: number;
}

/** What solving a choreography takes (src/core/solver/solve_cost.h). */
export interface SolveCost {
  frames: number;
  bytes: number;
  pairsBeforePasses: number;
  pairsPerPass: number;
  passCap: number;
}

/** The bounds of the file format (src/core/model/validation.h, choreography_json.h). */
export interface RuleLimits {
  maxDancers: number;
  maxCoordinate: number;
  maxFrames: number;
  maxFormations: number;
  maxPins: number;
  maxLinks: number;
  maxSpread: number;
  maxPasses: number;
  minRadius: number;
  maxRadius: number;
  maxInputBytes: number;
  minTempo: number;
  maxTempo: number;
  maxCounts: number;
  minStageSize: number;
  maxStageSize: number;
  maxOffset: number;
  maxSpacing: number;
  maxSpeed: number;
  maxAcceleration: number;
  maxTitleCharacters: number;
  maxNameCharacters: number;
  minStageScale: number;
  maxStageScale: number;
  maxCorner: number;
  maxAudioNameBytes: number;
}

/** The core's rules (web/solver/rules.js). */
export interface Rules {
  defaults: Settings;
  defaultTiming: Timing;
  defaultLimits: Limits;
  /** dancers: 0 for a motion of any group, else the exact count it moves. */
  motions: { name: string; dancers: number }[];
  solvers: string[];
  schedules: string[];
  limits: RuleLimits;
}

/** Every answer of the module: message is "" on success, else the core's explanation. */
export interface Answer {
  message: string;
}

export interface SolveAnswer extends Answer {
  /** n, the dancers of the choreography solved. */
  dancers?: number;
  /** Each frame's n (x, y) pairs, one frame after another. */
  frames?: Float64Array;
  times?: Float64Array;
  passes?: number;
  error?: number;
  history?: Float64Array;
  threads?: number;
  /** true when the module's memory ran out (drop the module). */
  outOfMemory?: boolean;
}

export interface ValidateAnswer extends Answer {
  /** The normalized choreography (every default filled in) as JSON text. */
  json?: string;
  cost?: SolveCost;
}

export interface AssignAnswer extends Answer {
  json?: string;
  travelBefore?: number;
  travelAfter?: number;
}

export interface CheckAnswer extends Answer {
  /** What `samba-choreo check` prints for the same choreography. */
  json?: string;
}

export type PassObserver = (pass: number, error: number) => void;

/** The raw bindings (src/wasm/bindings.cpp); samba.js is their wrapper. */
export interface SambaModule {
  _solve(text: string): SolveAnswer;
  _solve(text: string, onPass: PassObserver | null): SolveAnswer;
  _solve(text: string, onPass: PassObserver | null, threads: number): SolveAnswer;
  _threads(): number;
  _validate(text: string): ValidateAnswer;
  _assign(text: string, kept: number[]): AssignAnswer;
  _check(text: string, frames: Float64Array, times: Float64Array): CheckAnswer;
  _rules(): Rules;
}

export const MAX_TEXT_BYTES: number;
export const MAX_MODULE_BYTES: number;
export const THREADED_WORKER_NAME: string;

export class SambaError extends Error {}
export class OutOfMemoryError extends SambaError {}

export function canShareCores(): boolean;
export function createSolver(options?: { wasmBinary?: ArrayBuffer | Uint8Array; threads?: boolean }): Promise<Solver>;
export function framesToPoints(frames: ArrayLike<number>, n: number): [number, number][][];
export function toResultFormat(flat: FlatResult): Result;

export interface FlatResult {
  n: number;
  frames: Float64Array;
  times?: Float64Array;
  passes: number;
  error: number;
  history: Float64Array;
  threads: number;
}

/** The result in the file format's result shape. */
export interface Result {
  frames: [number, number][][];
  times?: number[];
  passes: number;
  error: number;
  history: number[];
}

/** A dancer faster than the speed limit from time t[0] to t[1]. */
export interface SpeedWarning {
  dancer: number;
  speed: number;
  perCount: number;
  t: [number, number];
  seconds: [number, number];
  count: [number, number];
}

/** A dancer accelerating more than the limit: t, seconds and count of its two steps' frames. */
export interface AccelerationWarning {
  dancer: number;
  acceleration: number;
  t: [number, number, number];
  seconds: [number, number, number];
  count: [number, number, number];
}

/** Two dancers at a time: their distance then. */
export interface ClosestPair {
  dancers: [number, number];
  distance: number;
  t: number;
  seconds: number;
  count: number;
}

/** The separation proof (src/core/tools/proof.h). */
export interface SeparationProof {
  limit: number;
  kept: boolean;
  margin: number | null;
  closest: ClosestPair | null;
  straight: ClosestPair | null;
  forbidding: (ClosestPair & { held: 'start' | 'formation' | 'pins' | 'end'; formation?: number })[];
}

/** The checks (src/core/tools/checks.h) and the separation proof, as `samba-choreo check` prints
 * them. */
export interface Checks {
  limits: Limits;
  units: { metresPerFileUnit: number; secondsPerTime: number };
  spacing: ClosestPair[];
  speed: SpeedWarning[];
  fastest: SpeedWarning;
  acceleration: AccelerationWarning[];
  largestAcceleration: AccelerationWarning;
  offStage: { dancer: number; distance: number; t: number; seconds: number; count: number; at: [number, number]; edge: 'left' | 'right' | 'top' | 'bottom' }[];
  proof: SeparationProof;
}

/** What createSolver resolves to (samba.js's Solver). */
export interface Solver {
  readonly module: SambaModule;
  readonly rules: Readonly<Rules>;
  readonly threads: number;
  readonly memoryBytes: number;
  validate(text: string): { choreography: Choreography; cost: SolveCost };
  /** validate's answer with the choreography as the core's normalized JSON text. */
  validateText(text: string): { json: string; cost: SolveCost };
  assign(choreography: Choreography, kept?: number[]): { choreography: Choreography; travelBefore: number; travelAfter: number };
  solveFlat(choreography: Choreography, onPass?: PassObserver | null, options?: { threads?: number }): FlatResult;
  /** solveFlat of the choreography's JSON text. */
  solveFlatText(text: string, onPass?: PassObserver | null, options?: { threads?: number }): FlatResult;
  check(choreography: Choreography, result: { frames: Float64Array; times?: Float64Array }): Checks;
  solve(choreography: Choreography): Result;
  /** Grows the module's memory by `bytes` and writes every page of it, for a large solve to come. */
  reserve(bytes: number): void;
}
