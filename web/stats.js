// stats.js: how long the page takes to answer an edit: from the input event that made it to the end
// of the drawing of its computed choreography. Two clocks: from the moment the page handled the
// event (the page's own work: solving, drawing, the wait for an animation frame) and from the
// event's time stamp (the browser's input delivery too).
const SAMPLES_KEPT = 500;

export class EditTimings {
  constructor() {
    this.input = null; // {eventTime, handledTime} of the input event being handled, if any
    this.pending = null; // the timing of the edit whose answer awaits drawing
    this.samples = []; // [{fromHandling, fromEvent}]
    // An event's handlers all run in its task: the next task no longer handles it.
    for (const type of ['pointerdown', 'pointermove', 'pointerup', 'keydown', 'click', 'input', 'change', 'dblclick']) {
      window.addEventListener(
        type,
        (event) => {
          this.input = { eventTime: event.timeStamp, handledTime: performance.now() };
          setTimeout(() => {
            this.input = null;
          }, 0);
        },
        { capture: true },
      );
    }
  }

  // The timing to attach to a solve requested now.
  now() {
    return this.input ?? { eventTime: performance.now(), handledTime: performance.now() };
  }

  // The answer to the edit with this timing has been drawn.
  drawn(timing, now = performance.now()) {
    this.samples.push({ fromHandling: now - timing.handledTime, fromEvent: now - timing.eventTime });
    if (this.samples.length > SAMPLES_KEPT) this.samples.shift();
  }
}
