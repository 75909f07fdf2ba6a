// SPDX-License-Identifier: MIT
// timeline.js: the time under the stage: a slider for the time shown, the formations in time order
// (Start, the key formations as keyframes on a track, End), and buttons to step through them, add a
// key formation at the time shown and delete the one being edited. A keyframe is dragged to retime
// it (one undo step per drag); focused, arrows retime it and Delete removes it.
import { formationName } from '../piece/editor.js';
import { formationTime, formationsInOrder } from '../piece/state.js';
import { setAttribute, setProperty, setText } from './page-writes.js';

const KEYFRAME_DRAG_THRESHOLD = 3; // CSS pixels a keyframe moves before a press becomes a retime
const KEYFRAME_ARROW_STEP = 0.01; // the time an arrow key moves a focused keyframe
const SLIDER_STEPS = 1000; // the slider's max: its value is the time in thousandths

// Where the time t is, in words: "at the start", "at formation 2", "between formation 1 and the end".
function whereInTime(choreography, t) {
  const order = formationsInOrder(choreography);
  const at = order.find((formation) => formationTime(choreography, formation) === t);
  if (at !== undefined) return `at ${formationName(choreography, at)}`;
  const after = order.findIndex((formation) => formationTime(choreography, formation) > t);
  return `between ${formationName(choreography, order[after - 1])} and ${formationName(choreography, order[after])}`;
}

export function attachTimeline(elements, editor, placesAt) {
  const { time: slider, timeLabel, keyframes: track, playhead, goStart, goEnd, previousFormation, nextFormation, addFormation, deleteFormation, editing } = elements;

  function renderKeyframes() {
    const formations = editor.choreography.formations ?? [];
    const buttons = [...track.querySelectorAll('.keyframe')];
    for (let k = buttons.length; k < formations.length; ++k) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'keyframe';
      track.append(button);
      buttons.push(button);
    }
    buttons.slice(formations.length).forEach((button) => button.remove());
    formations.forEach(({ t }, k) => {
      const button = buttons[k];
      button.dataset.index = String(k);
      button.style.left = `${t * 100}%`;
      button.title = `Key formation ${k + 1} at t = ${t.toFixed(3)}: click to edit, drag to retime, Delete removes it`;
      button.setAttribute('aria-label', `Key formation ${k + 1} at t = ${t.toFixed(3)}`);
      button.setAttribute('aria-pressed', String(k === editor.formation));
      button.classList.toggle('selected', k === editor.formation);
    });
  }

  let shown = null; // what the timeline shows: redrawn only when one of these changes

  function render() {
    const { choreography, time } = editor;
    const showing = { time, formation: editor.formation, formations: choreography.formations, playing: editor.playing };
    if (shown && Object.keys(showing).every((key) => showing[key] === shown[key])) return;
    shown = showing;
    setProperty(slider, 'value', String(Math.round(time * SLIDER_STEPS)));
    const where = whereInTime(choreography, time);
    setAttribute(slider, 'aria-valuetext', `t = ${time.toFixed(2)}, ${where}`);
    setText(timeLabel, `t = ${time.toFixed(2)}`);
    setProperty(timeLabel, 'title', where);
    const formation = editor.formation;
    setText(editing, formation !== null ? `Editing ${formationName(choreography, formation)}` : `${editor.playing ? 'Playing' : 'Showing'} t = ${time.toFixed(2)}, ${where}`);
    playhead.style.left = `${time * 100}%`;
    renderKeyframes();
    setAttribute(goStart, 'aria-pressed', String(editor.formation === 'start'));
    setAttribute(goEnd, 'aria-pressed', String(editor.formation === 'end'));
    setProperty(previousFormation, 'disabled', time <= 0);
    setProperty(nextFormation, 'disabled', time >= 1);
    setProperty(deleteFormation, 'disabled', !Number.isInteger(editor.formation));
  }
  editor.listen((changes) => {
    if (changes.choreography || changes.time || changes.selection || changes.playing) render();
  });
  render();

  slider.addEventListener('input', () => editor.setTime(Number(slider.value) / SLIDER_STEPS));
  goStart.addEventListener('click', () => editor.setFormation('start'));
  goEnd.addEventListener('click', () => editor.setFormation('end'));
  previousFormation.addEventListener('click', () => editor.stepFormation(-1));
  nextFormation.addEventListener('click', () => editor.stepFormation(1));
  addFormation.addEventListener('click', () => editor.addFormation(placesAt));
  // Deletes key formation k; the focus goes to the keyframe that took its place (the Delete button is
  // disabled now), else the one before, else the button that adds one.
  function deleteAndRefocus(k) {
    editor.deleteFormation(k);
    const keyframes = track.querySelectorAll('.keyframe');
    (keyframes[k] ?? keyframes[k - 1] ?? addFormation).focus();
  }
  deleteFormation.addEventListener('click', () => {
    if (Number.isInteger(editor.formation)) deleteAndRefocus(editor.formation);
  });

  // The time under a pointer on the track: keyframes are placed in its padding box (inside its
  // border), start at the left edge, end at the right.
  function trackTime(clientX) {
    const left = track.getBoundingClientRect().left + track.clientLeft;
    return Math.min(Math.max((clientX - left) / track.clientWidth, 0), 1);
  }

  let drag = null;
  track.addEventListener('pointerdown', (event) => {
    if (!event.isPrimary || event.button > 0) return;
    const button = event.target.closest('.keyframe');
    if (!button) {
      // The empty track scrubs, like the slider.
      editor.setTime(trackTime(event.clientX));
      return;
    }
    const k = Number(button.dataset.index);
    editor.setFormation(k);
    track.setPointerCapture(event.pointerId);
    drag = { pointerId: event.pointerId, k, x: event.clientX, moved: false };
  });
  track.addEventListener('pointermove', (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    if (!drag.moved && Math.abs(event.clientX - drag.x) < KEYFRAME_DRAG_THRESHOLD) return;
    drag.moved = true;
    editor.retime(drag.k, trackTime(event.clientX));
  });
  const finish = (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    const { moved, k } = drag;
    drag = null;
    if (!moved) return;
    editor.finishGesture();
    editor.say(`Key formation ${k + 1} is now at t = ${editor.choreography.formations[k].t.toFixed(3)}.`);
  };
  track.addEventListener('pointerup', finish);
  track.addEventListener('pointercancel', (event) => {
    if (drag && event.pointerId === drag.pointerId) editor.cancelGesture();
    drag = null;
  });
  // Keyboard: Enter or Space selects a focused keyframe, arrows retime it, Delete removes it.
  track.addEventListener('click', (event) => {
    const button = event.target.closest('.keyframe');
    if (button && event.detail === 0) editor.setFormation(Number(button.dataset.index));
  });
  track.addEventListener('keydown', (event) => {
    const button = event.target.closest('.keyframe');
    if (!button) return;
    const k = Number(button.dataset.index);
    if (event.key === 'Delete' || event.key === 'Backspace') {
      event.preventDefault();
      event.stopPropagation();
      deleteAndRefocus(k);
    } else if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
      event.preventDefault();
      event.stopPropagation();
      const t = editor.choreography.formations[k].t + (event.key === 'ArrowLeft' ? -KEYFRAME_ARROW_STEP : KEYFRAME_ARROW_STEP);
      editor.retime(k, t, { commit: true });
      track.querySelectorAll('.keyframe')[k]?.focus();
    }
  });
}
