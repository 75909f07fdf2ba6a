// SPDX-License-Identifier: MIT
// view.js: the view of the stage: which part of it the canvas shows and how large. A uniform scale
// and an offset map stage units (x right, y down) to CSS pixels of the canvas:
//   canvas = offset + scale * stage.
// Zooming keeps the point under the pointer (or the canvas's centre) where it is. Pure: the canvas
// size is given, nothing here touches the page.

export const MIN_SCALE = 0.02;
export const MAX_SCALE = 40;
export const ZOOM_STEP = 1.25; // one press of + or -
const FIT_MARGIN = 14; // CSS pixels around what "fit" shows

const clampScale = (scale) => Math.min(Math.max(scale, MIN_SCALE), MAX_SCALE);

export class ViewTransform {
  constructor() {
    this.scale = 1;
    this.offset = [0, 0];
    this.size = [1, 1]; // the canvas in CSS pixels
  }

  toCanvas([x, y]) {
    return [this.offset[0] + x * this.scale, this.offset[1] + y * this.scale];
  }

  toStage([px, py]) {
    return [(px - this.offset[0]) / this.scale, (py - this.offset[1]) / this.scale];
  }

  // Shows the box {left, top, right, bottom} (stage units) whole and centred, with a margin.
  fit(box) {
    const width = Math.max(box.right - box.left, 1e-9);
    const height = Math.max(box.bottom - box.top, 1e-9);
    const room = [Math.max(this.size[0] - 2 * FIT_MARGIN, 1), Math.max(this.size[1] - 2 * FIT_MARGIN, 1)];
    this.scale = clampScale(Math.min(room[0] / width, room[1] / height));
    this.offset = [
      this.size[0] / 2 - ((box.left + box.right) / 2) * this.scale,
      this.size[1] / 2 - ((box.top + box.bottom) / 2) * this.scale,
    ];
  }

  // A new canvas size: the stage point at the old centre stays at the new centre.
  resize(width, height) {
    const center = this.toStage([this.size[0] / 2, this.size[1] / 2]);
    this.size = [Math.max(width, 1), Math.max(height, 1)];
    this.offset = [this.size[0] / 2 - center[0] * this.scale, this.size[1] / 2 - center[1] * this.scale];
  }

  // Multiplies the scale by `factor` (within the limits) about a canvas point, which stays put.
  zoomAt(factor, [px, py] = [this.size[0] / 2, this.size[1] / 2]) {
    const [sx, sy] = this.toStage([px, py]);
    this.scale = clampScale(this.scale * factor);
    this.offset = [px - sx * this.scale, py - sy * this.scale];
  }

  panBy(dx, dy) {
    this.offset = [this.offset[0] + dx, this.offset[1] + dy];
  }
}

// The box to fit for a choreography: the stage ({width, height} from the origin, or a box {left,
// top, right, bottom}) and every place of it (start, end, key formations, pins), so nothing opens
// out of view.
export function contentBox(choreography, stage) {
  return placesBox(choreography, { left: stage.left ?? 0, top: stage.top ?? 0, right: stage.right ?? stage.width, bottom: stage.bottom ?? stage.height });
}

// The box of every place of a choreography (start, end, key formations, pins), grown from `box` (by
// default empty). A loop, not Math.min(...places): a crowd's places overflow the call stack.
export function placesBox(choreography, box = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity }) {
  const include = ([x, y]) => {
    box.left = Math.min(box.left, x);
    box.right = Math.max(box.right, x);
    box.top = Math.min(box.top, y);
    box.bottom = Math.max(box.bottom, y);
  };
  choreography.start.forEach(include);
  choreography.end.forEach(include);
  (choreography.formations ?? []).forEach((formation) => formation.at.forEach(include));
  choreography.pins.forEach((pin) => include(pin.at));
  return box;
}
