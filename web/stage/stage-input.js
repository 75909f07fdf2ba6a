// SPDX-License-Identifier: MIT
// stage-input.js: pointer input on the stage, for mouse, pen and touch alike (the canvas has
// touch-action: none, so a drag is never taken for a scroll).
//   press a mark: select its dancer (shift: add or remove it) in that mark's formation; drag it:
//     move the selection there together (one undo step); with snapping to the grid on, the mark
//     dragged lands on a grid point and the rest of the selection moves as much
//   press a pin: select it; drag it: move it
//   drag a path (or a dancer drawn between formations): pin that dancer at that time and place
//   drag the empty stage: select with a box (shift: add to the selection); click it: unselect
//   double-click (double-tap) the empty stage or a path: add a dancer there
//   wheel: pan (shift: sideways); Ctrl+wheel, a trackpad's pinch: zoom about the pointer
//   two fingers: pinch to zoom, move to pan; the middle button: drag to pan
import { placesOf, setPlaces } from '../piece/state.js';
import { positionAt } from './curves.js';
import { hitTest } from './hit-test.js';

const DOUBLE_TAP_MS = 400;
const DOUBLE_TAP_DISTANCE = 24; // CSS pixels
const BOX_THRESHOLD = 4; // CSS pixels a press moves before it becomes a selection box
const WHEEL_ZOOM_RATE = 0.002; // per wheel pixel

export function attachStageInput(stage, editor) {
  const { canvas, view } = stage;
  const pointers = new Map(); // touch pointers down: id -> canvas point
  let gesture = null;
  let lastTap = null;
  let choiceBeforePress = null; // what was selected before the first finger came down

  const canvasPoint = (event) => {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const scene = () => ({ choreography: editor.choreography, result: stage.usableResult, view, formation: editor.formation, time: editor.time });

  // Dancers whose marks in the formation being edited (or whose figures at the time shown) lie in
  // the box.
  function dancersInBox(box) {
    const choreography = editor.choreography;
    const result = stage.usableResult;
    let points = [];
    if (editor.formation !== null) points = placesOf(choreography, editor.formation);
    else if (result) points = choreography.start.map((_, i) => positionAt(result.frames, result.n, i, editor.time, result.times));
    return points
      .map((place, i) => [view.toCanvas(place), i])
      .filter(([[x, y]]) => x >= box.x && x <= box.x + box.width && y >= box.y && y <= box.y + box.height)
      .map(([, i]) => i);
  }

  function pressMark(hit, event, point) {
    if (hit.formation !== editor.formation) editor.setFormation(hit.formation);
    const selected = editor.selection.includes(hit.dancer);
    if (event.shiftKey) {
      editor.toggle(hit.dancer);
      if (selected) return null;
    } else if (!selected) {
      editor.select([hit.dancer]);
    }
    const places = placesOf(editor.choreography, hit.formation);
    const moving = new Map(editor.selection.map((i) => [i, places[i]]));
    return { kind: 'move', formation: hit.formation, moving, dragged: hit.dancer, from: view.toStage(point) };
  }

  function startGesture(hit, event, point) {
    if (!hit) return { kind: 'box', from: point, shift: event.shiftKey, moved: false };
    if (hit.kind === 'mark') return pressMark(hit, event, point);
    if (hit.kind === 'pin') {
      editor.selectPin(hit.pin);
      return { kind: 'pin', pin: hit.pin };
    }
    if (hit.kind === 'figure') {
      if (event.shiftKey) editor.toggle(hit.dancer);
      else editor.select([hit.dancer]);
    }
    // A path or a figure: a drag makes a pin there; a click on a path is a click on the stage.
    return { kind: 'path', hit, from: point, moved: false };
  }

  canvas.addEventListener('pointerdown', (event) => {
    canvas.focus({ preventScroll: true });
    const point = canvasPoint(event);
    if (event.pointerType === 'touch') {
      pointers.set(event.pointerId, point);
      if (pointers.size === 1) choiceBeforePress = editor.choice;
      if (pointers.size === 2) {
        // A second finger: whatever the first began becomes a pinch, and its press is taken back.
        if (gesture?.kind === 'move' || gesture?.kind === 'pin' || gesture?.kind === 'path') editor.cancelGesture();
        if (choiceBeforePress) editor.restoreChoice(choiceBeforePress);
        stage.box = null;
        const [a, b] = [...pointers.values()];
        gesture = { kind: 'pinch', distance: Math.hypot(a[0] - b[0], a[1] - b[1]), middle: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] };
        canvas.setPointerCapture(event.pointerId);
        stage.requestDraw();
        return;
      }
    }
    if (!event.isPrimary) return;
    if (event.button === 1) {
      event.preventDefault();
      gesture = { kind: 'pan', last: point, pointerId: event.pointerId };
      canvas.setPointerCapture(event.pointerId);
      return;
    }
    if (event.button > 0) return;
    const hit = hitTest(scene(), point, event.pointerType);
    const doubleTap =
      lastTap && event.timeStamp - lastTap.time < DOUBLE_TAP_MS && Math.hypot(point[0] - lastTap.point[0], point[1] - lastTap.point[1]) < DOUBLE_TAP_DISTANCE;
    if (doubleTap && (!hit || hit.kind === 'trajectory')) {
      lastTap = null;
      gesture = null;
      editor.addDancer(view.toStage(point));
      return;
    }
    lastTap = !hit || hit.kind === 'trajectory' ? { time: event.timeStamp, point } : null;
    gesture = startGesture(hit, event, point);
    if (gesture) {
      gesture.pointerId = event.pointerId;
      canvas.setPointerCapture(event.pointerId);
    }
  });

  canvas.addEventListener('pointermove', (event) => {
    const point = canvasPoint(event);
    if (pointers.has(event.pointerId)) pointers.set(event.pointerId, point);
    if (gesture?.kind === 'pinch') {
      if (pointers.size < 2) return;
      const [a, b] = [...pointers.values()];
      const distance = Math.hypot(a[0] - b[0], a[1] - b[1]);
      const middle = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      stage.pan(middle[0] - gesture.middle[0], middle[1] - gesture.middle[1]);
      if (gesture.distance > 0 && distance > 0) stage.zoom(distance / gesture.distance, middle);
      gesture.distance = distance;
      gesture.middle = middle;
      return;
    }
    if (!gesture || event.pointerId !== gesture.pointerId) {
      if (!gesture && event.pointerType !== 'touch') hover(hitTest(scene(), point, event.pointerType));
      return;
    }
    const at = view.toStage(point);
    if (gesture.kind === 'pan') {
      stage.pan(point[0] - gesture.last[0], point[1] - gesture.last[1]);
      gesture.last = point;
    } else if (gesture.kind === 'move') {
      let [dx, dy] = [at[0] - gesture.from[0], at[1] - gesture.from[1]];
      if (stage.snapPlace) {
        const [x, y] = gesture.moving.get(gesture.dragged);
        const [sx, sy] = stage.snapPlace([x + dx, y + dy]);
        [dx, dy] = [sx - x, sy - y];
      }
      const places = new Map([...gesture.moving].map(([i, [x, y]]) => [i, [x + dx, y + dy]]));
      editor.preview(setPlaces(editor.choreography, gesture.formation, places));
    } else if (gesture.kind === 'pin') {
      if (editor.choreography.pins[gesture.pin]) editor.movePin(gesture.pin, at);
    } else if (gesture.kind === 'path') {
      if (!gesture.moved && Math.hypot(point[0] - gesture.from[0], point[1] - gesture.from[1]) < BOX_THRESHOLD) return;
      gesture.moved = true;
      // The first move makes the pin; the rest of the drag moves it.
      editor.addPin(gesture.hit.dancer, gesture.hit.t, at);
      gesture = { kind: 'pin', pin: editor.pin, pointerId: gesture.pointerId };
    } else if (gesture.kind === 'box') {
      if (!gesture.moved && Math.hypot(point[0] - gesture.from[0], point[1] - gesture.from[1]) < BOX_THRESHOLD) return;
      gesture.moved = true;
      const [x0, y0] = gesture.from;
      stage.box = { x: Math.min(x0, point[0]), y: Math.min(y0, point[1]), width: Math.abs(point[0] - x0), height: Math.abs(point[1] - y0) };
      stage.requestDraw();
    }
  });

  function finish(event) {
    if (pointers.has(event.pointerId)) pointers.delete(event.pointerId);
    if (!gesture) return;
    if (gesture.kind === 'pinch') {
      if (pointers.size === 0) gesture = null;
      return;
    }
    if (event.pointerId !== gesture.pointerId) return;
    const ended = gesture;
    gesture = null;
    if (ended.kind === 'move' || ended.kind === 'pin') editor.finishGesture();
    else if (ended.kind === 'path' && !ended.moved && ended.hit.kind === 'trajectory') editor.clearSelection();
    else if (ended.kind === 'box') {
      if (ended.moved) {
        const inside = dancersInBox(stage.box);
        stage.box = null;
        stage.requestDraw();
        editor.select(inside, { add: ended.shift });
        if (!ended.shift && inside.length === 0) editor.clearSelection();
      } else if (!ended.shift) {
        editor.clearSelection();
      }
    }
  }
  canvas.addEventListener('pointerup', finish);
  canvas.addEventListener('pointercancel', (event) => {
    if (gesture && gesture.kind !== 'pinch' && event.pointerId === gesture.pointerId) {
      editor.cancelGesture();
      stage.box = null;
      gesture = null;
      stage.requestDraw();
    }
    finish(event);
  });
  canvas.addEventListener('pointerleave', () => {
    if (!gesture) hover(null);
  });

  function hover(hit) {
    const same = (a, b) => a?.kind === b?.kind && a?.dancer === b?.dancer && a?.formation === b?.formation && a?.pin === b?.pin && a?.t === b?.t;
    if (same(hit, stage.hovered)) return;
    stage.hovered = hit;
    canvas.style.cursor = hit ? (hit.kind === 'trajectory' ? 'crosshair' : 'grab') : '';
    stage.requestDraw();
  }

  canvas.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      // Lines or pages of scrolling, in pixels.
      const unit = event.deltaMode === 1 ? 16 : event.deltaMode === 2 ? canvas.clientHeight : 1;
      if (event.ctrlKey || event.metaKey) stage.zoom(Math.exp(-event.deltaY * unit * WHEEL_ZOOM_RATE), canvasPoint(event));
      else if (event.shiftKey) stage.pan(-(event.deltaY || event.deltaX) * unit, 0);
      else stage.pan(-event.deltaX * unit, -event.deltaY * unit);
    },
    { passive: false },
  );
}
