// state.js: the choreography being edited (in the file format of the brief), its edits and their
// undo/redo history. Every edit returns a new choreography; nothing here mutates its input.

export const STAGE = { width: 800, height: 500 };

export const DEFAULT_SETTINGS = Object.freeze({
  motion: 'samba',
  frames: 30,
  radius: 150,
  spread: 8,
  schedule: 'halving',
  step: 0.5,
  maxPasses: 1000,
  tolerance: 1e-6,
});

export const MOTIONS = ['linear', 'dynamic', 'spiral', 'sam', 'lisama', 'samba'];

// The closed-form motions of the paper are defined for one group size only.
const MOTION_DANCER_COUNT = { dynamic: 2, spiral: 2, sam: 3 };

// "" when `motion` can move n dancers, else why not.
export function motionProblem(motion, n) {
  const needed = MOTION_DANCER_COUNT[motion];
  if (needed === undefined || needed === n) return '';
  return `${motion} moves exactly ${needed === 2 ? 'two' : 'three'} dancers`;
}

const PALETTE = ['#d1495b', '#00798c', '#edae49', '#30638e', '#6a4c93', '#66a182', '#e07a5f', '#3d405b'];

export function dancerColor(choreography, i) {
  return choreography.dancers[i]?.color || PALETTE[i % PALETTE.length];
}

export function dancerName(choreography, i) {
  return choreography.dancers[i]?.name || `Dancer ${i + 1}`;
}

// A choreography with every optional field present (the links default to a chain in dancer order,
// as in the file format).
export function withDefaults({ start, end, dancers, links, pins, formations, settings }) {
  const n = start.length;
  return {
    format: 'samba',
    version: 1,
    start: start.map(([x, y]) => [x, y]),
    end: end.map(([x, y]) => [x, y]),
    dancers: Array.from({ length: n }, (_, i) => ({ name: dancers?.[i]?.name ?? '', color: dancers?.[i]?.color ?? '' })),
    links: links ? links.map(([a, b]) => [a, b]) : Array.from({ length: Math.max(n - 1, 0) }, (_, i) => [i, i + 1]),
    pins: pins ? structuredClone(pins) : [],
    ...(formations?.length ? { formations: structuredClone(formations) } : {}),
    settings: { ...DEFAULT_SETTINGS, ...settings },
  };
}

export function moveDancer(choreography, dancer, which, point) {
  const next = structuredClone(choreography);
  next[which][dancer] = [point[0], point[1]];
  return next;
}

// A new dancer has no computed motion yet: in each key formation it stands where a straight walk
// from its start to its end would be at that formation's time.
export function addDancer(choreography, start, end) {
  const next = structuredClone(choreography);
  next.start.push([start[0], start[1]]);
  next.end.push([end[0], end[1]]);
  next.dancers.push({ name: '', color: '' });
  next.formations?.forEach(({ t, at }) => at.push([start[0] + (end[0] - start[0]) * t, start[1] + (end[1] - start[1]) * t]));
  return keepMotionValid(next);
}

export function deleteDancer(choreography, dancer) {
  const next = structuredClone(choreography);
  const renumber = (i) => (i > dancer ? i - 1 : i);
  next.start.splice(dancer, 1);
  next.end.splice(dancer, 1);
  next.dancers.splice(dancer, 1);
  next.links = next.links.filter((link) => !link.includes(dancer)).map((link) => link.map(renumber));
  next.pins = next.pins.filter((pin) => pin.dancer !== dancer).map((pin) => ({ ...pin, dancer: renumber(pin.dancer) }));
  next.formations?.forEach((formation) => formation.at.splice(dancer, 1));
  return keepMotionValid(next);
}

// ---- pins: {dancer, t, at}, this dancer is at this place at this time ----

// A pin at the exact time of a key formation must agree with it (the validator refuses a pin that
// does not), so a pin and a formation at one time move together.
function agreeAtFormations(choreography, dancer, t, at) {
  choreography.formations?.forEach((formation) => {
    if (formation.t === t) formation.at[dancer] = [at[0], at[1]];
  });
}

function agreeWithPins(choreography, dancer, t, at) {
  choreography.pins.forEach((pin) => {
    if (pin.dancer === dancer && pin.t === t) pin.at = [at[0], at[1]];
  });
}

export function addPin(choreography, dancer, t, at) {
  const next = structuredClone(choreography);
  next.pins.push({ dancer, t, at: [at[0], at[1]] });
  agreeWithPins(next, dancer, t, at);
  agreeAtFormations(next, dancer, t, at);
  return next;
}

export function movePin(choreography, pin, at) {
  const next = structuredClone(choreography);
  const { dancer, t } = next.pins[pin];
  agreeWithPins(next, dancer, t, at);
  agreeAtFormations(next, dancer, t, at);
  return next;
}

export function deletePin(choreography, pin) {
  const next = structuredClone(choreography);
  next.pins.splice(pin, 1);
  return next;
}

// ---- key formations: {t, at: one point per dancer}, strictly between start (0) and end (1) ----

// The closest times two key formations may have (the timeline's resolution).
export const FORMATION_TIME_STEP = 0.001;

// Where a key formation at time t goes in the (increasing) list, or -1 when one is already there.
function formationSlot(choreography, t) {
  const formations = choreography.formations ?? [];
  if (formations.some((formation) => formation.t === t)) return -1;
  const after = formations.findIndex((formation) => formation.t > t);
  return after === -1 ? formations.length : after;
}

// Adds a key formation at t with the given places (pins at that very time keep their places).
// Returns {choreography, index} or null when t is not strictly inside (0, 1) or is taken.
export function addFormation(choreography, t, places) {
  if (!(t > 0 && t < 1)) return null;
  const index = formationSlot(choreography, t);
  if (index === -1) return null;
  const next = structuredClone(choreography);
  const at = places.map(([x, y]) => [x, y]);
  next.pins.forEach((pin) => {
    if (pin.t === t) at[pin.dancer] = [pin.at[0], pin.at[1]];
  });
  // The first key formation goes where withDefaults puts the field (before `settings`), so a
  // choreography reads the same whether it was edited here or opened from its link.
  const { settings, ...rest } = next;
  const withFormations = { ...rest, formations: next.formations ?? [], settings };
  withFormations.formations.splice(index, 0, { t, at });
  return { choreography: withFormations, index };
}

export function moveFormationPoint(choreography, formation, dancer, at) {
  const next = structuredClone(choreography);
  next.formations[formation].at[dancer] = [at[0], at[1]];
  agreeWithPins(next, dancer, next.formations[formation].t, at);
  return next;
}

// The times formation k may take: strictly after the one before, before the one after, inside (0, 1).
export function formationTimeRange(choreography, k) {
  const formations = choreography.formations;
  const low = k > 0 ? formations[k - 1].t + FORMATION_TIME_STEP : FORMATION_TIME_STEP;
  const high = k + 1 < formations.length ? formations[k + 1].t - FORMATION_TIME_STEP : 1 - FORMATION_TIME_STEP;
  return [low, high];
}

// Formation k at time t, kept strictly in order and inside (0, 1). Returns the choreography
// unchanged when no time is left or the time is that of a pin placing a dancer elsewhere.
export function retimeFormation(choreography, k, t) {
  const [low, high] = formationTimeRange(choreography, k);
  if (!(low <= high)) return choreography;
  const time = Math.min(Math.max(t, low), high);
  const formation = choreography.formations[k];
  const clash = choreography.pins.some(
    (pin) => pin.t === time && (pin.at[0] !== formation.at[pin.dancer][0] || pin.at[1] !== formation.at[pin.dancer][1]),
  );
  if (clash || time === formation.t) return choreography;
  const next = structuredClone(choreography);
  next.formations[k].t = time;
  return next;
}

// Without key formations a choreography has no `formations` field, as in files that predate them.
export function deleteFormation(choreography, k) {
  const next = structuredClone(choreography);
  next.formations.splice(k, 1);
  if (next.formations.length === 0) delete next.formations;
  return next;
}

export function hasLink(choreography, a, b) {
  return choreography.links.some(([p, q]) => (p === a && q === b) || (p === b && q === a));
}

export function toggleLink(choreography, a, b) {
  const next = structuredClone(choreography);
  if (hasLink(choreography, a, b)) next.links = next.links.filter(([p, q]) => !((p === a && q === b) || (p === b && q === a)));
  else next.links.push([a, b]);
  return next;
}

export function renameDancer(choreography, dancer, name) {
  const next = structuredClone(choreography);
  next.dancers[dancer].name = name;
  return next;
}

export function changeSettings(choreography, changes) {
  const next = structuredClone(choreography);
  Object.assign(next.settings, changes);
  return next;
}

// A change of group size can leave a two- or three-dancer motion behind: fall back to SAMBA, which
// moves any group.
function keepMotionValid(choreography) {
  if (motionProblem(choreography.settings.motion, choreography.start.length)) choreography.settings.motion = 'samba';
  return choreography;
}

// Undo/redo over whole choreographies. A drag previews many states and commits once, so one drag
// is one undo step.
export class History {
  constructor(initial) {
    this.past = [];
    this.present = initial;
    this.future = [];
    this.previewBase = null;
  }

  commit(next) {
    const base = this.previewBase ?? this.present;
    this.previewBase = null;
    if (JSON.stringify(base) === JSON.stringify(next)) {
      this.present = next;
      return false;
    }
    this.past.push(base);
    this.present = next;
    this.future = [];
    return true;
  }

  preview(next) {
    this.previewBase ??= this.present;
    this.present = next;
  }

  get canUndo() {
    return this.past.length > 0;
  }

  get canRedo() {
    return this.future.length > 0;
  }

  undo() {
    if (!this.canUndo) return false;
    this.future.push(this.present);
    this.present = this.past.pop();
    return true;
  }

  redo() {
    if (!this.canRedo) return false;
    this.past.push(this.present);
    this.present = this.future.pop();
    return true;
  }
}
