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

export function addDancer(choreography, start, end) {
  const next = structuredClone(choreography);
  next.start.push([start[0], start[1]]);
  next.end.push([end[0], end[1]]);
  next.dancers.push({ name: '', color: '' });
  next.formations?.forEach((formation) => formation.at.push([start[0], start[1]]));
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
