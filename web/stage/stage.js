// SPDX-License-Identifier: MIT
// stage.js: the stage canvas: its view (zoom and pan, fit to the piece), the drawn result, and
// drawing at most once per animation frame. Input on it is in stage-input.js.
import { whenIdle } from '../panels/page-writes.js';
import { STAGE } from '../piece/state.js';
import { positionAt } from './curves.js';
import { StageView } from './render.js';
import { ViewTransform, ZOOM_STEP, contentBox } from './view.js';

export class Stage {
  constructor(canvas, editor) {
    this.canvas = canvas;
    this.editor = editor;
    this.view = new ViewTransform();
    this.renderer = new StageView(canvas, this.view);
    this.result = null; // the drawn answer of the solver: {id, n, frames, times?, passes, context, ...} (solving.js)
    this.hovered = null;
    this.box = null;
    this.drawRequested = false;
    this.heldUntil = 0;
    this.beforeDraw = []; // fn(now): runs first in each drawing (playback advances the time there)
    this.afterDraw = []; // fn(now): runs after each drawing
    this.drawMilliseconds = []; // how long each of the last drawings took, for measurements
    // The last drawings, for measurements: [{at (performance.now() at its end), dancers, paths:
    // 'steadied', 'first' (SAMBA's first pass) or null (none drawn), time (the time shown)}].
    this.drawings = [];
    this.floorBox = null; // () => the real stage as a box in file units (stage-units.js), or null
    this.snapPlace = null; // place => the grid point a dragged place lands on (stage-units.js), or null
    // Whether the view shows the whole piece as Fit left it: a canvas that changes size (a window
    // made narrower, a phone turned) then fits the piece again, where a view zoomed or moved by
    // hand keeps its centre.
    this.fitted = true;
    // A crowd's pixel layer, made once the page is idle whatever the piece, so that a crowd opened
    // later finds it made: making it took 14 to 17 ms of the 24 to 37 ms task that opens a crowd of
    // 1000 (prepare below makes it at once for a crowd already open).
    // One wait at a time: a window dragged to a new size resizes the canvas many times.
    let reserving = false;
    const reserveWhenIdle = () => {
      if (reserving) return;
      reserving = true;
      whenIdle(2000).then(() => {
        reserving = false;
        this.renderer.reserveCrowd();
      });
    };
    new ResizeObserver(() => {
      this.renderer.resize();
      this.renderer.prepare(editor.dancerCount);
      reserveWhenIdle();
      if (this.fitted) this.fit();
      this.requestDraw();
    }).observe(canvas);
    this.renderer.resize();
    reserveWhenIdle();
    editor.listen((changes) => {
      if (changes.choreography) this.renderer.prepare(editor.dancerCount);
      if (changes.opened) this.fit();
      if (changes.choreography || changes.selection || changes.time) this.requestDraw();
    });
  }

  setResult(result) {
    this.result = result;
    this.heldUntil = 0;
    this.requestDraw();
  }

  // Draws nothing for up to `milliseconds` or until the next result: a result about to come would
  // make the drawing made meanwhile stale at once.
  hold(milliseconds) {
    this.heldUntil = performance.now() + milliseconds;
  }

  // The result when it is of the piece as it stands (a result for another group size belongs to an
  // earlier piece and cannot be drawn over this one).
  get usableResult() {
    return this.result && this.result.n === this.editor.dancerCount ? this.result : null;
  }

  requestDraw() {
    if (this.drawRequested) return;
    this.drawRequested = true;
    requestAnimationFrame((now) => this.draw(now));
  }

  draw(now) {
    this.drawRequested = false;
    if (performance.now() < this.heldUntil) {
      this.requestDraw();
      return;
    }
    this.beforeDraw.forEach((hook) => hook(now));
    const { editor } = this;
    const began = performance.now();
    this.renderer.draw({
      choreography: editor.choreography,
      result: this.usableResult,
      time: editor.time,
      formation: editor.formation,
      selection: editor.selection,
      pin: editor.pin,
      hovered: this.hovered,
      box: this.box,
    });
    const ended = performance.now();
    this.drawMilliseconds.push(ended - began);
    if (this.drawMilliseconds.length > 500) this.drawMilliseconds.shift();
    const paths = this.usableResult ? (this.usableResult.full ? 'steadied' : 'first') : null;
    this.drawings.push({ at: ended, dancers: editor.dancerCount, paths, time: editor.time });
    if (this.drawings.length > 500) this.drawings.shift();
    this.afterDraw.forEach((hook) => hook(now));
  }

  // Every dancer's place at time t on the drawn paths (straight from start to end before any).
  placesAt(t) {
    const { choreography } = this.editor;
    const result = this.usableResult;
    if (result) return choreography.start.map((_, i) => positionAt(result.frames, result.n, i, t, result.times));
    return choreography.start.map(([x, y], i) => [x + (choreography.end[i][0] - x) * t, y + (choreography.end[i][1] - y) * t]);
  }

  get drawnNames() {
    return this.renderer.drawnNames;
  }

  // ---- the view ----

  fit() {
    this.view.fit(contentBox(this.editor.choreography, this.floorBox?.() ?? STAGE));
    this.fitted = true;
    this.requestDraw();
  }

  zoom(factor, canvasPoint) {
    this.view.zoomAt(factor, canvasPoint);
    this.fitted = false;
    this.requestDraw();
  }

  zoomIn() {
    this.zoom(ZOOM_STEP);
  }

  zoomOut() {
    this.zoom(1 / ZOOM_STEP);
  }

  pan(dx, dy) {
    this.view.panBy(dx, dy);
    this.fitted = false;
    this.requestDraw();
  }

  // A stage point in page coordinates (CSS pixels from the viewport's corner).
  toPage(point) {
    const box = this.canvas.getBoundingClientRect();
    const [x, y] = this.view.toCanvas(point);
    return [box.left + x, box.top + y];
  }
}
