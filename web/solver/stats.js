// SPDX-License-Identifier: MIT
// stats.js: how long the page takes to answer an edit: from the input event that made it to the end
// of the first drawing of its computed paths (solving.js: SAMBA's first pass, or the whole
// computation when that comes first), and to the drawing of the steadied choreography (the full
// computation). Two clocks: from the moment the page handled the event (the page's own work:
// solving, drawing, the wait for an animation frame) and from the event's time stamp (the browser's
// input delivery too).
const SAMPLES_KEPT = 500;

export class EditTimings {
  constructor() {
    this.input = null; // {eventTime, handledTime} of the input event being handled, if any
    this.samples = []; // first drawings: [{fromHandling, fromEvent}]
    this.fullSamples = []; // drawings of the steadied choreography: [{fromHandling, fromEvent}]
    this.firstDrawings = 0; // how many first drawings there have been (the samples keep the last few)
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

  // An answer to the edit with this timing has been drawn: its first, its full one, or both.
  drawn(timing, { first, full }, now = performance.now()) {
    const sample = { fromHandling: now - timing.handledTime, fromEvent: now - timing.eventTime };
    if (first) ++this.firstDrawings;
    for (const [kept, list] of [[first, this.samples], [full, this.fullSamples]]) {
      if (!kept) continue;
      list.push(sample);
      if (list.length > SAMPLES_KEPT) list.shift();
    }
  }
}
