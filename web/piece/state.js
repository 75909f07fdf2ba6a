// SPDX-License-Identifier: MIT
// state.js: the choreography being edited (in the file format of the brief), its edits and their
// undo/redo history. Every edit returns a new choreography that shares what it did not change with
// the old one; nothing here mutates its input.
import { motionProblem, rules } from '../solver/rules.js';

export const STAGE = { width: 800, height: 500 };

// A coordinate made with Math.sin or Math.cos, to a millionth of a unit: engines' sines and cosines
// differ in the last bit (V8's and Firefox's do on the drone show's heart), while a product and a
// quotient round the same everywhere, so a piece made in any browser is the very same piece.
export const engineNeutral = (value) => Math.round(value * 1e6) / 1e6;

// A choreography with every optional field present, the settings' defaults those of the core (the
// links default to a chain in dancer order, as in the file format). The stage, timing and limits are
// kept when given (timing and limits completed with the core's defaults); a piece without them is
// left without, as files before them were: the core then fits a stage to the places
// (src/core/model/stage.h) and takes its default timing and limits.
export function withDefaults({ title, start, end, dancers, links, pins, formations, settings, stage, timing, limits }) {
  const n = start.length;
  return {
    format: 'samba',
    version: 1,
    title: title ?? '',
    start: start.map(([x, y]) => [x, y]),
    end: end.map(([x, y]) => [x, y]),
    dancers: Array.from({ length: n }, (_, i) => dancerEntry(dancers?.[i]?.name ?? '', dancers?.[i]?.color ?? '', dancers?.[i]?.straight === true)),
    links: links ? links.map(([a, b]) => [a, b]) : Array.from({ length: Math.max(n - 1, 0) }, (_, i) => [i, i + 1]),
    pins: pins ? structuredClone(pins) : [],
    ...(formations?.length ? { formations: structuredClone(formations) } : {}),
    settings: { ...rules().defaults, ...settings },
    ...(stage ? { stage: { ...structuredClone(stage), hashes: stage.hashes ?? 'college' } } : {}),
    ...(timing ? { timing: { ...rules().defaultTiming, ...timing } } : {}),
    ...(limits ? { limits: { ...rules().defaultLimits, ...limits } } : {}),
  };
}

// A dancer's entry as the core writes it: `straight` only for a dancer kept on straight lines.
const dancerEntry = (name, color, straight) => (straight ? { name, color, straight: true } : { name, color });

// ---- formations: 'start', 'end' or the index of a key formation ----

export function formationTime(choreography, formation) {
  if (formation === 'start') return 0;
  if (formation === 'end') return 1;
  return choreography.formations[formation].t;
}

// The formation at exactly time t, or null.
export function formationAt(choreography, t) {
  if (t === 0) return 'start';
  if (t === 1) return 'end';
  const k = (choreography.formations ?? []).findIndex((formation) => formation.t === t);
  return k === -1 ? null : k;
}

export function formationExists(choreography, formation) {
  return formation === 'start' || formation === 'end' || (Number.isInteger(formation) && formation >= 0 && formation < (choreography.formations?.length ?? 0));
}

// Every formation in time order: start, the key formations, end.
export function formationsInOrder(choreography) {
  return ['start', ...(choreography.formations ?? []).map((_, k) => k), 'end'];
}

export function placesOf(choreography, formation) {
  if (formation === 'start' || formation === 'end') return choreography[formation];
  return choreography.formations[formation].at;
}

// The choreography with some dancers at new places in one formation: `places` maps dancer indices
// to points. A place in a key formation moves the pins at that formation's time with it (the
// validator refuses a pin and a formation that disagree).
export function setPlaces(choreography, formation, places) {
  const moved = (points) => points.map((point, i) => (places.has(i) ? [places.get(i)[0], places.get(i)[1]] : point));
  if (formation === 'start' || formation === 'end') return { ...choreography, [formation]: moved(choreography[formation]) };
  const formations = choreography.formations.map((keyFormation, k) => (k === formation ? { ...keyFormation, at: moved(keyFormation.at) } : keyFormation));
  const { t } = choreography.formations[formation];
  const pins = choreography.pins.map((pin) => (pin.t === t && places.has(pin.dancer) ? { ...pin, at: [places.get(pin.dancer)[0], places.get(pin.dancer)[1]] } : pin));
  return { ...choreography, pins, formations };
}

// A new dancer stands at `place` in every formation (start, end and each key formation) until it is
// moved; it is unnamed, uncoloured and holds no hands.
export function addDancer(choreography, place) {
  const at = () => [place[0], place[1]];
  return keepMotionValid({
    ...choreography,
    start: [...choreography.start, at()],
    end: [...choreography.end, at()],
    dancers: [...choreography.dancers, { name: '', color: '' }],
    ...(choreography.formations ? { formations: choreography.formations.map((formation) => ({ ...formation, at: [...formation.at, at()] })) } : {}),
  });
}

// Removes dancers from the whole piece: their places in every formation, their links and pins; the
// other dancers are renumbered in order.
export function deleteDancers(choreography, indices) {
  const gone = new Set(indices);
  const newIndex = [];
  let next = 0;
  for (let i = 0; i < choreography.start.length; ++i) newIndex.push(gone.has(i) ? -1 : next++);
  const kept = (list) => list.filter((_, i) => !gone.has(i));
  return keepMotionValid({
    ...choreography,
    start: kept(choreography.start),
    end: kept(choreography.end),
    dancers: kept(choreography.dancers),
    links: choreography.links.filter(([a, b]) => !gone.has(a) && !gone.has(b)).map(([a, b]) => [newIndex[a], newIndex[b]]),
    pins: choreography.pins.filter((pin) => !gone.has(pin.dancer)).map((pin) => ({ ...pin, dancer: newIndex[pin.dancer] })),
    ...(choreography.formations ? { formations: choreography.formations.map((formation) => ({ ...formation, at: kept(formation.at) })) } : {}),
  });
}

// ---- pins: {dancer, t, at}, this dancer is at this place at this time ----

// A pin at the exact time of a key formation must agree with it (the validator refuses a pin that
// does not), and two pins of one dancer at one time must agree: a pin moves them with it.
function placeAtTime(choreography, dancer, t, at) {
  const point = () => [at[0], at[1]];
  const pins = choreography.pins.map((pin) => (pin.dancer === dancer && pin.t === t ? { ...pin, at: point() } : pin));
  if (!choreography.formations) return { ...choreography, pins };
  const formations = choreography.formations.map((formation) =>
    formation.t === t ? { ...formation, at: formation.at.map((place, i) => (i === dancer ? point() : place)) } : formation,
  );
  return { ...choreography, pins, formations };
}

export function addPin(choreography, dancer, t, at) {
  return placeAtTime({ ...choreography, pins: [...choreography.pins, { dancer, t, at: [at[0], at[1]] }] }, dancer, t, at);
}

export function movePin(choreography, pin, at) {
  const { dancer, t } = choreography.pins[pin];
  return placeAtTime(choreography, dancer, t, at);
}

export function deletePin(choreography, pin) {
  return { ...choreography, pins: choreography.pins.filter((_, p) => p !== pin) };
}

// ---- key formations: {t, at: one point per dancer}, strictly between start (0) and end (1) ----

// The closest times two key formations may have (the timeline's resolution).
export const FORMATION_TIME_STEP = 0.001;

// Times on the timeline's grid, as short decimals (0.35, not 0.35000000000000003).
export const roundTime = (t) => Math.round(t / FORMATION_TIME_STEP) / Math.round(1 / FORMATION_TIME_STEP);

// Where a key formation at time t goes in the (increasing) list, or -1 when one is already there.
function formationSlot(choreography, t) {
  const formations = choreography.formations ?? [];
  if (formations.some((formation) => formation.t === t)) return -1;
  const after = formations.findIndex((formation) => formation.t > t);
  return after === -1 ? formations.length : after;
}

// Adds a key formation at t with the given places (pins at that very time keep their places).
// Returns {choreography, index} or null when t is not strictly inside (0, 1), is taken, or the
// piece has as many key formations as the core allows.
export function addFormation(choreography, t, places) {
  if (!(t > 0 && t < 1)) return null;
  if ((choreography.formations?.length ?? 0) >= rules().limits.maxFormations) return null;
  const index = formationSlot(choreography, t);
  if (index === -1) return null;
  const at = places.map(([x, y]) => [x, y]);
  choreography.pins.forEach((pin) => {
    if (pin.t === t) at[pin.dancer] = [pin.at[0], pin.at[1]];
  });
  const formations = [...(choreography.formations ?? [])];
  formations.splice(index, 0, { t, at });
  // The first key formation goes where withDefaults puts the field (just before `settings`, the
  // fields after it staying after it), so a choreography reads the same whether it was edited here
  // or opened from its link.
  if (choreography.formations) return { choreography: { ...choreography, formations }, index };
  const fields = Object.entries(choreography).flatMap(([key, value]) => (key === 'settings' ? [['formations', formations], [key, value]] : [[key, value]]));
  return { choreography: Object.fromEntries(fields), index };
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
  return { ...choreography, formations: choreography.formations.map((keyFormation, j) => (j === k ? { ...keyFormation, t: time } : keyFormation)) };
}

// Without key formations a choreography has no `formations` field, as in files that predate them.
export function deleteFormation(choreography, k) {
  const formations = choreography.formations.filter((_, j) => j !== k);
  if (formations.length > 0) return { ...choreography, formations };
  const { formations: _deleted, ...rest } = choreography;
  return rest;
}

// ---- links, names, colours, settings ----

export function hasLink(choreography, a, b) {
  return choreography.links.some(([p, q]) => (p === a && q === b) || (p === b && q === a));
}

export function toggleLink(choreography, a, b) {
  const links = hasLink(choreography, a, b)
    ? choreography.links.filter(([p, q]) => !((p === a && q === b) || (p === b && q === a)))
    : [...choreography.links, [a, b]];
  return { ...choreography, links };
}

export function renameDancer(choreography, dancer, name) {
  return { ...choreography, dancers: choreography.dancers.map((entry, i) => (i === dancer ? { ...entry, name } : entry)) };
}

export function retitle(choreography, title) {
  return { ...choreography, title };
}

// The dancers `indices` kept on straight lines (straight) or steadied with the others.
export function setStraight(choreography, indices, straight) {
  const chosen = new Set(indices);
  return { ...choreography, dancers: choreography.dancers.map((entry, i) => (chosen.has(i) ? dancerEntry(entry.name, entry.color, straight) : entry)) };
}

// Gives the dancers one colour ("" for the palette's).
export function recolorDancers(choreography, indices, color) {
  const chosen = new Set(indices);
  return { ...choreography, dancers: choreography.dancers.map((entry, i) => (chosen.has(i) ? { ...entry, color } : entry)) };
}

export function changeSettings(choreography, changes) {
  return { ...choreography, settings: { ...choreography.settings, ...changes } };
}

// A change of group size can leave a two- or three-dancer motion behind: fall back to the core's
// default motion (SAMBA, which moves any group).
function keepMotionValid(choreography) {
  if (!motionProblem(choreography.settings.motion, choreography.start.length)) return choreography;
  return changeSettings(choreography, { motion: rules().defaults.motion });
}

// Undo/redo over whole choreographies. A gesture (a drag, a held arrow key, a slider) previews many
// states and commits once, so it is one undo step.
export class History {
  constructor(initial) {
    this.past = [];
    this.present = initial;
    this.future = [];
    this.previewBase = null;
    // What each step did, in words (Undo says it): pastLabels[k] made the state after past[k];
    // futureLabels[k] made future[k].
    this.pastLabels = [];
    this.futureLabels = [];
  }

  // Names the step that made the present ("" leaves it unnamed).
  label(text) {
    if (this.past.length > 0 && text) this.pastLabels[this.past.length - 1] = text;
  }

  get undoLabel() {
    return this.pastLabels[this.past.length - 1] ?? '';
  }

  get redoLabel() {
    return this.futureLabels[this.future.length - 1] ?? '';
  }

  // Makes `next` the present as one undo step (after a preview: one step from before the preview).
  // Returns whether it differs from what it replaces.
  commit(next) {
    const base = this.previewBase ?? this.present;
    this.previewBase = null;
    // Pieces of different sizes differ: a crowd opened is not written out twice to be compared.
    if (base.start.length === next.start.length && JSON.stringify(base) === JSON.stringify(next)) {
      this.present = base;
      return false;
    }
    this.past.push(base);
    this.pastLabels[this.past.length - 1] = '';
    this.present = next;
    this.future = [];
    this.futureLabels = [];
    return true;
  }

  preview(next) {
    this.previewBase ??= this.present;
    this.present = next;
  }

  get previewing() {
    return this.previewBase !== null;
  }

  // Ends a preview without a step: the present is what it was before the preview.
  cancelPreview() {
    if (this.previewBase === null) return;
    this.present = this.previewBase;
    this.previewBase = null;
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
    this.futureLabels[this.future.length - 1] = this.pastLabels[this.past.length - 1] ?? '';
    this.pastLabels.length = this.past.length - 1;
    this.present = this.past.pop();
    return true;
  }

  redo() {
    if (!this.canRedo) return false;
    this.past.push(this.present);
    this.pastLabels[this.past.length - 1] = this.futureLabels[this.future.length - 1] ?? '';
    this.futureLabels.length = this.future.length - 1;
    this.present = this.future.pop();
    return true;
  }
}
