// interaction.js: pointer and keyboard input on the stage. Pointer events cover mouse, pen and
// touch alike; the canvas has touch-action: none so a drag is never taken for a scroll.

const DOUBLE_TAP_MS = 400;
const DOUBLE_TAP_DISTANCE = 24; // CSS pixels

// Reach around a handle, in CSS pixels: a finger is less precise than a mouse.
function reach(pointerType) {
  return pointerType === 'touch' ? 22 : 12;
}

// handlers: {hitTest(canvasPoint, reach) -> hit | null (a start or end handle, a pin, a key
//   formation's place or a point of a trajectory), press(hit, {toggleLink}) -> whether the hit is
//   then dragged, clearSelection(), dragMove(hit, stagePoint, eventTime), dragEnd(hit),
//   addDancerAt(stagePoint), hover(hit | null), deleteSelected(), undo(), redo(), togglePlay()}
// A hit of kind 'trajectory' is a point of a drawn curve: dragging it makes a pin (dragMove turns
// the hit into one), while a tap on it counts as a tap on the empty stage (double tap adds a dancer).
export function attachInteraction(canvas, view, handlers) {
  let drag = null;
  let lastEmptyTap = null;

  const canvasPoint = (event) => {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };

  canvas.addEventListener('pointerdown', (event) => {
    if (!event.isPrimary || event.button > 0) return;
    const point = canvasPoint(event);
    const hit = handlers.hitTest(point, reach(event.pointerType));
    const isDoubleTap =
      lastEmptyTap &&
      event.timeStamp - lastEmptyTap.time < DOUBLE_TAP_MS &&
      Math.hypot(point[0] - lastEmptyTap.point[0], point[1] - lastEmptyTap.point[1]) < DOUBLE_TAP_DISTANCE;
    if (hit && !(hit.kind === 'trajectory' && isDoubleTap)) {
      lastEmptyTap = hit.kind === 'trajectory' ? { time: event.timeStamp, point } : null;
      if (!handlers.press(hit, { toggleLink: event.shiftKey })) return;
      canvas.setPointerCapture(event.pointerId);
      drag = { pointerId: event.pointerId, hit };
      return;
    }
    if (isDoubleTap) {
      lastEmptyTap = null;
      handlers.addDancerAt(view.toStage(point));
    } else {
      lastEmptyTap = { time: event.timeStamp, point };
      handlers.clearSelection();
    }
  });

  canvas.addEventListener('pointermove', (event) => {
    const point = canvasPoint(event);
    if (drag && event.pointerId === drag.pointerId) {
      handlers.dragMove(drag.hit, view.toStage(point), event.timeStamp);
      return;
    }
    if (event.pointerType !== 'touch') handlers.hover(handlers.hitTest(point, reach(event.pointerType)));
  });

  const finish = (event) => {
    if (!drag || event.pointerId !== drag.pointerId) return;
    const { hit } = drag;
    drag = null;
    if (hit.kind === 'trajectory') handlers.clearSelection(); // a tap on a curve, not a drag
    else handlers.dragEnd(hit);
  };
  canvas.addEventListener('pointerup', finish);
  canvas.addEventListener('pointercancel', finish);
  canvas.addEventListener('pointerleave', () => {
    if (!drag) handlers.hover(null);
  });

  document.addEventListener('keydown', (event) => {
    const target = event.target;
    const typing = target instanceof HTMLInputElement || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement;
    const command = event.ctrlKey || event.metaKey;
    const key = event.key.toLowerCase();
    if (command && key === 'z' && !typing) {
      event.preventDefault();
      if (event.shiftKey) handlers.redo();
      else handlers.undo();
    } else if (command && key === 'y' && !typing) {
      event.preventDefault();
      handlers.redo();
    } else if (typing) {
      return;
    } else if (event.key === 'Delete' || event.key === 'Backspace') {
      event.preventDefault();
      handlers.deleteSelected();
    } else if (event.key === ' ') {
      event.preventDefault();
      handlers.togglePlay();
    } else if (event.key === 'Escape') {
      handlers.clearSelection();
    }
  });
}
