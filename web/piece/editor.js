// SPDX-License-Identifier: MIT
// editor.js: the piece being edited and everything the user has in hand: the choreography and its
// undo history, the selected dancers (or pin), the formation being edited, the time shown and the
// status line. Every user operation is a method here; the page's modules turn clicks, drags and keys
// into these calls and redraw when told. No DOM: it runs (and is tested) under Node.
//
// A formation is 'start', 'end' or the index of a key formation; `formation` is the one being
// edited (its marks are the ones a selection, the arrow keys, paste and arrange act on), or null
// when the time shown lies between formations. `time` is in [0, 1].
//
// `playing` is whether playback runs (playback.js moves the time then); choosing a formation or a
// time pauses it.
//
// listen(fn) calls fn(changes) after every operation, changes holding true for what changed:
//   choreography  the piece changed (recompute and redraw)      committed  a finished edit (one undo step)
//   opened        a whole new piece (fit the view to it)          selection, time, playing, status
import { limitsOf } from '../panels/warnings.js';
import { rules } from '../solver/rules.js';
import { arrangeSelection, freeSpot, spacingsFor } from './arrange.js';
import { dancerName, dancersPhrase } from './dancers.js';
import {
  FORMATION_TIME_STEP,
  History,
  addDancer,
  addFormation,
  addPin,
  changeSettings,
  deleteDancers,
  deleteFormation,
  deletePin,
  formationAt,
  formationExists,
  formationTime,
  formationsInOrder,
  hasLink,
  movePin,
  placesOf,
  recolorDancers,
  renameDancer,
  retitle,
  retimeFormation,
  roundTime,
  setPlaces,
  setStraight,
  toggleLink,
} from './state.js';

// Pasted text larger than this cannot be places copied from the stage.
const MAX_PASTE_CHARS = 1 << 20;
const PLACES_FORMAT = 'samba-places';
// The stage of a piece that has none before the page knows the one the core fits to it: the 800 x
// 500 units the app first showed, 16 x 10 m.
const OLD_STAGE = Object.freeze({ width: 16, depth: 10, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0], hashes: 'college' });

export function formationName(choreography, formation) {
  if (formation === 'start') return 'the start';
  if (formation === 'end') return 'the end';
  return `formation ${formation + 1} (t = ${choreography.formations[formation].t.toFixed(2)})`;
}

// The first sentence of a message, without its full stop or a closing aside in brackets: "Removed
// Ana from the piece (Undo brings this dancer back)." gives "Removed Ana from the piece".
const firstSentence = (text) =>
  text
    .split(/(?<=[.:!?])\s/u)[0]
    .replace(/[.:]$/u, '')
    .replace(/\s*\([^()]*\)$/u, '');

const sameSelection = (a, b) => a.length === b.length && a.every((value, k) => value === b[k]);

export class Editor {
  constructor(initial) {
    this.history = new History(initial);
    this.selection = []; // dancer indices, increasing
    this.lead = null; // the dancer selected last: where "next dancer" goes on from
    this.pin = null; // the selected pin's index, or null
    this.formation = 'start';
    this.time = 0;
    this.playing = false;
    this.status = { text: '', problem: false, untilCommit: false };
    this.listeners = [];
    // Where a key formation added or retimed at time t goes: the timeline's grid, or the nearest
    // count when formations snap to counts (timing.js).
    this.snapTime = roundTime;
    // The real stage the piece is on (its own, or the one the core fits to it: stage-units.js sets
    // this), which new dancers and arrangements are placed on.
    this.floor = () => this.choreography.stage ?? OLD_STAGE;
  }

  get choreography() {
    return this.history.present;
  }

  get dancerCount() {
    return this.choreography.start.length;
  }

  // The spacing and speed limits of the piece (the core's defaults where it has none).
  get limits() {
    return limitsOf(this.choreography);
  }

  listen(listener) {
    this.listeners.push(listener);
  }

  emit(changes) {
    this.listeners.forEach((listener) => listener(changes));
  }

  // ---- the status line: a message lasts until the next edit, a problem also until the next
  // selection or time (a problem with a link until the next edit, which replaces the link) ----

  say(text, { problem = false, untilCommit = false } = {}) {
    this.status = { text, problem, untilCommit };
    // The first thing said after an edit says what the edit did: what Undo says it undid.
    if (this.unlabelled && !problem) this.history.label(firstSentence(text));
    this.unlabelled = false;
    this.emit({ status: true });
  }

  warn(text, options) {
    this.say(text, { ...options, problem: true });
  }

  clearStatus({ committed = false } = {}) {
    if (!this.status.text || (!committed && (this.status.untilCommit || !this.status.problem))) return false;
    this.status = { text: '', problem: false, untilCommit: false };
    return true;
  }

  // ---- edits ----

  // A finished edit: one undo step, called `label` (else by what is said next, see say). Returns
  // whether the piece changed.
  commit(next, label = '') {
    const finishing = this.history.previewing;
    if (!this.history.commit(next)) {
      this.emit({ choreography: true });
      return false;
    }
    this.history.label(label);
    this.unlabelled = label === '';
    // An edit's message is new; a gesture's was said while it ran (a pin being dragged).
    this.afterEdit({ clearStatus: !finishing });
    return true;
  }

  // A state inside a gesture (a drag, a held arrow key, a slider being moved): shown and computed,
  // made one undo step by finishGesture.
  preview(next) {
    if (!this.history.previewing && this.clearStatus({ committed: true })) this.emit({ status: true });
    this.history.preview(next);
    this.emit({ choreography: true, gesture: true });
  }

  finishGesture() {
    if (!this.history.previewing) return false;
    return this.commit(this.choreography);
  }

  cancelGesture() {
    if (!this.history.previewing) return;
    this.history.cancelPreview();
    this.emit({ choreography: true });
  }

  // Keeps the selection, the pin and the formation pointing at things that exist.
  afterEdit({ opened = false, clearStatus = true } = {}) {
    const n = this.dancerCount;
    this.selection = this.selection.filter((i) => i < n);
    if (this.lead !== null && this.lead >= n) this.lead = null;
    if (this.pin !== null && this.pin >= this.choreography.pins.length) this.pin = null;
    if (this.formation !== null && !formationExists(this.choreography, this.formation)) this.formation = formationAt(this.choreography, this.time);
    if (clearStatus) this.clearStatus({ committed: true });
    this.emit({ choreography: true, committed: true, opened, selection: true, time: true, status: true });
  }

  // A whole new piece (a file, a link, an example, a blank piece): the selection starts afresh on
  // its start formation.
  open(next, message = '') {
    this.pause();
    this.history.cancelPreview();
    this.selection = [];
    this.lead = null;
    this.pin = null;
    this.formation = 'start';
    this.time = 0;
    this.history.commit(next);
    this.afterEdit({ opened: true });
    if (message) this.say(message);
  }

  undo() {
    this.history.cancelPreview();
    const label = this.history.undoLabel;
    if (!this.history.undo()) return;
    this.afterEdit();
    this.say(`Undid: ${label || 'the last edit'}. Redo (Ctrl+Shift+Z) does it again.`);
  }

  redo() {
    this.history.cancelPreview();
    const label = this.history.redoLabel;
    if (!this.history.redo()) return;
    this.afterEdit();
    this.say(`Redid: ${label || 'the edit undone'}.`);
  }

  // ---- selection ----

  selectionChanged() {
    this.unlabelled = false;
    this.clearStatus();
    this.emit({ selection: true, status: true });
  }

  // Selects the dancers (adding them to the selection with `add`); a pin is unselected.
  select(indices, { add = false } = {}) {
    const next = [...new Set([...(add ? this.selection : []), ...indices])].sort((a, b) => a - b);
    const lead = indices.length ? indices.at(-1) : this.lead;
    if (sameSelection(next, this.selection) && this.pin === null && lead === this.lead) return;
    this.selection = next;
    this.lead = lead;
    this.pin = null;
    this.selectionChanged();
  }

  // Shift-click: in or out of the selection.
  toggle(dancer) {
    if (!this.selection.includes(dancer)) return this.select([dancer], { add: true });
    this.selection = this.selection.filter((i) => i !== dancer);
    this.lead = this.selection.at(-1) ?? null;
    this.selectionChanged();
  }

  selectAll() {
    this.select(Array.from({ length: this.dancerCount }, (_, i) => i));
  }

  clearSelection() {
    if (this.selection.length === 0 && this.pin === null) return;
    this.selection = [];
    this.pin = null;
    this.selectionChanged();
  }

  // What is selected and edited, to come back to (a press that turns out to start a pinch).
  get choice() {
    return { selection: this.selection, lead: this.lead, pin: this.pin, formation: this.formation, time: this.time };
  }

  restoreChoice({ selection, lead, pin, formation, time }) {
    Object.assign(this, { selection, lead, pin, formation, time });
    this.emit({ selection: true, time: true });
  }

  selectPin(pin) {
    this.selection = [];
    this.pin = pin;
    this.selectionChanged();
  }

  // The next (step 1) or previous (step -1) dancer after the one selected last, alone.
  selectNext(step) {
    const n = this.dancerCount;
    const from = this.lead ?? (step > 0 ? -1 : 0);
    const dancer = (((from + step) % n) + n) % n;
    this.select([dancer]);
    const place = this.formation !== null ? placesOf(this.choreography, this.formation)[dancer] : null;
    const where = place ? `, at ${Math.round(place[0])}, ${Math.round(place[1])} in ${formationName(this.choreography, this.formation)}` : '';
    this.say(`${dancerName(this.choreography, dancer)} (${dancer + 1} of ${n})${where}.`);
  }

  // ---- the formation being edited and the time shown ----

  setFormation(formation) {
    if (!formationExists(this.choreography, formation)) return;
    this.pause();
    this.formation = formation;
    this.time = formationTime(this.choreography, formation);
    this.clearStatus();
    this.emit({ time: true, selection: true, status: true });
  }

  // The time shown; `playback` when playback moves it (anyone else pauses it).
  setTime(t, { playback = false } = {}) {
    if (!playback) this.pause();
    const time = Math.min(Math.max(t, 0), 1);
    this.formation = formationAt(this.choreography, time);
    this.time = time;
    const cleared = this.clearStatus();
    this.emit({ time: true, selection: true, status: cleared });
  }

  play() {
    if (this.playing) return;
    if (this.time >= 1) this.setTime(0);
    this.playing = true;
    this.emit({ playing: true });
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    this.emit({ playing: true });
  }

  togglePlay() {
    if (this.playing) this.pause();
    else this.play();
  }

  // The previous (-1) or next (1) formation in time from the time shown.
  stepFormation(step) {
    const order = formationsInOrder(this.choreography).map((formation) => ({ formation, t: formationTime(this.choreography, formation) }));
    const target = step > 0 ? order.find(({ t }) => t > this.time) : order.findLast(({ t }) => t < this.time);
    if (target) this.setFormation(target.formation);
  }

  // The formation being edited, or a message saying how to choose one.
  editedFormation(doing) {
    if (this.formation !== null) return this.formation;
    this.warn(`To ${doing}, choose a formation first: Start, End or a key formation on the timeline (Page Up and Page Down step through them).`);
    return null;
  }

  // ---- dancers ----

  // Adds a dancer standing at `place` in every formation (a free place near the stage's centre when
  // none is given) and selects it.
  addDancer(place = null) {
    const choreography = this.choreography;
    if (this.dancerCount >= rules().limits.maxDancers) {
      this.warn(`A piece has at most ${rules().limits.maxDancers} dancers.`);
      return;
    }
    const occupied = formationsInOrder(choreography).flatMap((formation) => placesOf(choreography, formation));
    const stage = this.floor();
    const box = { left: stage.corner[0], top: stage.corner[1], right: stage.corner[0] + stage.width * stage.scale, bottom: stage.corner[1] + stage.depth * stage.scale };
    const at = place ?? freeSpot(occupied, box, spacingsFor(stage, this.limits.spacing).usual);
    this.commit(addDancer(choreography, at));
    const added = this.dancerCount - 1;
    this.selection = [added];
    this.lead = added;
    this.pin = null;
    this.emit({ selection: true });
    this.say(`Added ${dancerName(this.choreography, added)}: it stands in the same place in every formation until you move it.`);
  }

  // Deletes what is selected: the pin, or the dancers (from the whole piece: asks first, by
  // returning 'confirm', when a key formation is being edited, where Delete could be taken to remove
  // them from that formation only), or with nothing selected the key formation being edited.
  // Returns 'done', 'confirm' or 'nothing'.
  deleteSelection({ confirmed = false } = {}) {
    const choreography = this.choreography;
    if (this.pin !== null) {
      const pin = choreography.pins[this.pin];
      const label = `${dancerName(choreography, pin.dancer)} at t = ${pin.t.toFixed(2)}`;
      const index = this.pin;
      this.pin = null;
      this.commit(deletePin(choreography, index));
      this.say(`Removed the pin of ${label}.`);
      return 'done';
    }
    if (this.selection.length === 0) {
      if (Number.isInteger(this.formation)) {
        this.deleteFormation(this.formation);
        return 'done';
      }
      return 'nothing';
    }
    if (this.selection.length === this.dancerCount) {
      this.warn('A piece keeps at least one dancer: unselect one to delete the others.');
      return 'nothing';
    }
    if (Number.isInteger(this.formation) && !confirmed) return 'confirm';
    const phrase = dancersPhrase(choreography, this.selection);
    const gone = this.selection;
    this.selection = [];
    this.lead = null;
    this.commit(deleteDancers(choreography, gone));
    this.say(`Removed ${phrase} from the piece (Undo brings ${gone.length === 1 ? 'this dancer' : 'them'} back).`);
    return 'done';
  }

  deleteDancer(dancer) {
    this.selection = [dancer];
    this.pin = null;
    return this.deleteSelection({ confirmed: true });
  }

  // Returns "" when the name was taken, else the problem (the name is then left as it was): the
  // core's rule refuses it when problem(name) gives its message.
  rename(dancer, name, problem) {
    const refused = problem(name);
    if (refused) {
      this.warn(`That name cannot be used: ${refused}. ${dancerName(this.choreography, dancer)} keeps the name it had.`);
      return refused;
    }
    const before = dancerName(this.choreography, dancer);
    this.commit(renameDancer(this.choreography, dancer, name), name ? `renamed ${before} “${name}”` : `took the name of ${before} away`);
    return '';
  }

  // The piece's title: refused (returning why) when the core's rule refuses it (problem(title)
  // gives its message or ""); one over the longest allowed is cut to it, with a message.
  retitle(title, problem) {
    const most = rules().limits.maxTitleCharacters;
    const characters = Array.from(title);
    const cut = characters.length > most ? characters.slice(0, most).join('') : title;
    const refused = problem(cut);
    if (refused) {
      this.warn(`That title cannot be used: ${refused}. The piece keeps its title.`);
      return refused;
    }
    if (cut === this.choreography.title) return '';
    this.commit(retitle(this.choreography, cut), `titled the piece “${cut}”`);
    if (cut !== title) this.warn(`The title was cut to its first ${most} characters: a title has at most ${most}.`);
    else this.say(cut ? `The piece is called “${cut}”: its files and link carry the name.` : 'The piece has no title now.');
    return '';
  }

  recolor(indices, color) {
    this.commit(recolorDancers(this.choreography, indices, color), `recoloured ${dancersPhrase(this.choreography, indices)}`);
  }

  // The selected dancers on straight lines at constant speed (a straight path), or steadied with the
  // others again when every one of them is already straight.
  toggleStraight() {
    if (this.selection.length === 0) {
      this.warn('Select the dancers to give a straight path first.');
      return;
    }
    const phrase = dancersPhrase(this.choreography, this.selection);
    const straight = !this.selection.every((i) => this.choreography.dancers[i].straight);
    this.commit(setStraight(this.choreography, this.selection, straight));
    const one = this.selection.length === 1;
    this.say(straight
      ? `${phrase} ${one ? 'takes a straight path' : 'take straight paths'}: straight lines at constant speed between ${one ? 'its' : 'their'} places, the others steadied around ${one ? 'it' : 'them'}.`
      : `${phrase} ${one ? 'moves' : 'move'} with the others again (steadied).`);
  }

  // Mirrors the selected dancers (every dancer when none is selected) across the stage's centre
  // line in the formation being edited: x about `centre[0]` (a line across the audience's view is
  // `axis` 0) or y about centre[1] (axis 1, an audience at the left or right).
  mirror(centre, axis) {
    const formation = this.editedFormation('mirror dancers');
    if (formation === null) return;
    const dancers = this.selection.length > 0 ? this.selection : Array.from({ length: this.dancerCount }, (_, i) => i);
    const places = placesOf(this.choreography, formation);
    const flipped = (point) => (axis === 0 ? [2 * centre[0] - point[0], point[1]] : [point[0], 2 * centre[1] - point[1]]);
    const phrase = this.selection.length > 0 ? dancersPhrase(this.choreography, dancers) : 'every dancer';
    if (!this.commit(setPlaces(this.choreography, formation, new Map(dancers.map((i) => [i, flipped(places[i])]))))) {
      this.say(`${phrase} already ${dancers.length === 1 ? 'stands' : 'stand'} mirrored to ${dancers.length === 1 ? 'itself' : 'themselves'}: nothing changed.`);
      return;
    }
    this.say(`Mirrored ${phrase} across the centre line in ${formationName(this.choreography, formation)}.`);
  }

  // Hands held, or let go, between the two selected dancers.
  toggleLink() {
    if (this.selection.length !== 2) return;
    const [a, b] = this.selection;
    this.commit(toggleLink(this.choreography, a, b));
    const linked = hasLink(this.choreography, a, b);
    this.say(`${dancersPhrase(this.choreography, [a, b])} ${linked ? 'now hold hands' : 'no longer hold hands'}.`);
  }

  // ---- places in the formation being edited ----

  // Moves the selected dancers by (dx, dy) stage units, as a preview: a held arrow key is one step,
  // finished by finishGesture.
  nudge(dx, dy) {
    const formation = this.editedFormation('move dancers with the arrow keys');
    if (formation === null || this.selection.length === 0) return;
    const places = placesOf(this.choreography, formation);
    this.preview(setPlaces(this.choreography, formation, new Map(this.selection.map((i) => [i, [places[i][0] + dx, places[i][1] + dy]]))));
  }

  arrange(kind) {
    const formation = this.editedFormation(`arrange dancers in a ${kind}`);
    if (formation === null) return;
    if (this.selection.length < 2) {
      this.warn(`Select the dancers to arrange in a ${kind} (shift-click, drag a box, or Ctrl+A for everyone).`);
      return;
    }
    const stage = this.floor();
    const arranged = arrangeSelection(placesOf(this.choreography, formation), this.selection, kind, stage, this.limits.spacing);
    if (arranged.problem) {
      this.warn(`${dancersPhrase(this.choreography, this.selection)} cannot be arranged in a ${kind} on this stage: ${arranged.problem}. Choose a block, fewer dancers or a larger stage; nothing moved.`);
      return;
    }
    this.commit(setPlaces(this.choreography, formation, arranged.places));
    const apart = Number((arranged.spacing / stage.scale).toPrecision(3));
    this.say(`Arranged ${dancersPhrase(this.choreography, this.selection)} in a ${kind} in ${formationName(this.choreography, formation)}, ${apart} ${stage.unit} apart.`);
  }

  // The selected dancers' places in the formation being edited, as text for the clipboard, or null.
  copyPlaces() {
    const formation = this.editedFormation('copy places');
    if (formation === null) return null;
    if (this.selection.length === 0) {
      this.warn('Select the dancers whose places to copy first.');
      return null;
    }
    const places = placesOf(this.choreography, formation);
    this.say(`Copied the places of ${dancersPhrase(this.choreography, this.selection)} in ${formationName(this.choreography, formation)}: paste them into another formation with Ctrl+V.`);
    return JSON.stringify({ format: PLACES_FORMAT, version: 1, places: this.selection.map((dancer) => ({ dancer, at: places[dancer] })) });
  }

  // Pastes places copied by copyPlaces into the formation being edited: onto the selected dancers
  // in order when as many are selected, onto the dancers they were copied from when none is.
  pastePlaces(text) {
    const formation = this.editedFormation('paste places');
    if (formation === null) return;
    const copied = readPlaces(text, this.dancerCount);
    if (typeof copied === 'string') {
      this.warn(`Nothing was pasted: ${copied}. Your piece is unchanged.`);
      return;
    }
    let targets;
    if (this.selection.length === copied.length) targets = this.selection;
    else if (this.selection.length === 0 && copied.every(({ dancer }) => dancer < this.dancerCount)) targets = copied.map(({ dancer }) => dancer);
    else {
      const selected = this.selection.length === 0 ? 'the dancers they were copied from are not all in this piece' : `${this.selection.length} ${this.selection.length === 1 ? 'is' : 'are'} selected`;
      this.warn(`Nothing was pasted: ${copied.length} ${copied.length === 1 ? 'place was' : 'places were'} copied but ${selected}. Select ${copied.length} ${copied.length === 1 ? 'dancer' : 'dancers'} to paste onto. Your piece is unchanged.`);
      return;
    }
    this.commit(setPlaces(this.choreography, formation, new Map(targets.map((dancer, k) => [dancer, copied[k].at]))));
    this.selection = [...targets].sort((a, b) => a - b);
    this.emit({ selection: true });
    this.say(`Pasted ${copied.length} ${copied.length === 1 ? 'place' : 'places'} into ${formationName(this.choreography, formation)}.`);
  }

  // ---- pins ----

  addPin(dancer, t, at) {
    this.preview(addPin(this.choreography, dancer, t, at));
    this.pin = this.choreography.pins.length - 1;
    this.selection = [];
    this.emit({ selection: true });
    this.say(`Pinned ${dancerName(this.choreography, dancer)} at t = ${t.toFixed(2)}: drag the diamond to move it, Delete removes it.`);
  }

  movePin(pin, at) {
    this.preview(movePin(this.choreography, pin, at));
  }

  // ---- key formations ----

  // Adds a key formation at the time shown, a copy of the dancers' places there (`placesAt(t)`).
  // From the start, the end or a key formation it goes halfway to the next one (halfway back from
  // the end), never on top of another.
  addFormation(placesAt) {
    const choreography = this.choreography;
    if ((choreography.formations?.length ?? 0) >= rules().limits.maxFormations) {
      this.warn(`A piece has at most ${rules().limits.maxFormations} key formations.`);
      return;
    }
    let t = this.snapTime(this.time);
    if (this.formation !== null || t < FORMATION_TIME_STEP || t > 1 - FORMATION_TIME_STEP) {
      const times = formationsInOrder(choreography).map((formation) => formationTime(choreography, formation));
      const from = this.formation !== null ? formationTime(choreography, this.formation) : Math.min(Math.max(t, 0), 1);
      const next = times.find((time) => time > from);
      const previous = times.findLast((time) => time < from);
      t = this.snapTime(next !== undefined ? (from + next) / 2 : (from + previous) / 2);
    }
    const existing = formationAt(choreography, t);
    if (existing !== null && this.formation === null) {
      this.setFormation(existing);
      this.say(`There is already a formation at t = ${t.toFixed(3)}: it is selected.`);
      return;
    }
    const added = existing === null ? addFormation(choreography, t, placesAt(t)) : null;
    if (!added) {
      this.warn(`There is no room for another key formation at t = ${t.toFixed(3)}: formations are at least ${FORMATION_TIME_STEP} apart.`);
      return;
    }
    this.commit(added.choreography);
    this.setFormation(added.index);
    this.say(`Added a key formation at t = ${t.toFixed(2)}: drag its triangles to change it, drag its keyframe to retime it.`);
  }

  deleteFormation(k) {
    const { t } = this.choreography.formations[k];
    this.commit(deleteFormation(this.choreography, k));
    this.say(`Deleted the key formation at t = ${t.toFixed(2)}.`);
  }

  // Retimes key formation k as a preview (a keyframe being dragged) or as one step (`commit`).
  retime(k, t, { commit = false } = {}) {
    const next = retimeFormation(this.choreography, k, this.snapTime(t));
    if (commit) this.commit(next);
    else this.preview(next);
    this.formation = k;
    this.time = this.choreography.formations[k].t;
    this.emit({ time: true, selection: true });
  }

  // ---- settings ----

  changeSettings(changes, { gesture = false } = {}) {
    const next = changeSettings(this.choreography, changes);
    if (gesture) this.preview(next);
    else this.commit(next);
  }
}

// The places in text from copyPlaces, as [{dancer, at}] in dancer order, or a message saying why the
// text is not that (the clipboard is untrusted: anything may have been copied).
export function readPlaces(text, dancerCount) {
  if (typeof text !== 'string' || text.length === 0) return 'the clipboard is empty';
  if (text.length > MAX_PASTE_CHARS) return 'the clipboard holds too much text to be copied places';
  let value;
  try {
    value = JSON.parse(text);
  } catch {
    return 'the clipboard holds no dancers’ places (copy some with Ctrl+C first)';
  }
  if (value?.format !== PLACES_FORMAT || !Array.isArray(value.places) || value.places.length === 0) return 'the clipboard holds no dancers’ places (copy some with Ctrl+C first)';
  const { maxCoordinate, maxDancers } = rules().limits;
  if (value.places.length > Math.min(maxDancers, dancerCount)) return `the clipboard holds ${value.places.length} places, more than the piece has dancers`;
  const places = [];
  const seen = new Set();
  for (const entry of value.places) {
    const at = entry?.at;
    const valid =
      Number.isInteger(entry?.dancer) &&
      entry.dancer >= 0 &&
      !seen.has(entry.dancer) &&
      Array.isArray(at) &&
      at.length === 2 &&
      at.every((coordinate) => typeof coordinate === 'number' && Number.isFinite(coordinate) && Math.abs(coordinate) <= maxCoordinate);
    if (!valid) return 'the copied places are damaged';
    seen.add(entry.dancer);
    places.push({ dancer: entry.dancer, at: [at[0], at[1]] });
  }
  return places.sort((a, b) => a.dancer - b.dancer);
}
