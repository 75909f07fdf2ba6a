// SPDX-License-Identifier: MIT
// labels.js: where text goes beside a mark so that it covers no mark and no other label: the first
// free place of eight around the mark (right, left, above, below, then the four corners), or none.
// Rectangles {x, y, width, height} in any one unit (CSS pixels on the stage, picture pixels in an
// export). Taken rectangles are filed by the square cells they cover, so that a candidate is
// checked against the few near it: with every label checked against every one before it, placing
// names took 50 to 60 ms of the opening of the 1000-drone example in a CPU profile (16 ms with the
// cells).
const overlaps = (a, b) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

export class LabelPlacer {
  constructor(cell = 64) {
    this.cell = cell;
    this.cells = new Map();
  }

  *keys({ x, y, width, height }) {
    const { cell } = this;
    for (let cx = Math.floor(x / cell); cx <= Math.floor((x + width) / cell); ++cx)
      for (let cy = Math.floor(y / cell); cy <= Math.floor((y + height) / cell); ++cy) yield `${cx},${cy}`;
  }

  free(rect) {
    for (const key of this.keys(rect)) if (this.cells.get(key)?.some((other) => overlaps(rect, other))) return false;
    return true;
  }

  // Marks a rectangle taken (a mark, or a label placed).
  take(rect) {
    for (const key of this.keys(rect)) {
      if (!this.cells.has(key)) this.cells.set(key, []);
      this.cells.get(key).push(rect);
    }
  }

  // A mark of radius r at (x, y): its square taken.
  takeMark([x, y], r) {
    this.take({ x: x - r, y: y - r, width: 2 * r, height: 2 * r });
  }

  // The place for a label of `width` x `height` beside the point, `gap` from it, taken; null where
  // none of the eight is free.
  place([x, y], width, height, gap) {
    const middle = y - height / 2;
    const candidates = [
      { x: x + gap, y: middle },
      { x: x - gap - width, y: middle },
      { x: x - width / 2, y: y - gap - height },
      { x: x - width / 2, y: y + gap },
      { x: x + gap * 0.7, y: y - gap * 0.7 - height },
      { x: x - gap * 0.7 - width, y: y - gap * 0.7 - height },
      { x: x + gap * 0.7, y: y + gap * 0.7 },
      { x: x - gap * 0.7 - width, y: y + gap * 0.7 },
    ];
    for (const corner of candidates) {
      const rect = { ...corner, width, height };
      if (this.free(rect)) {
        this.take(rect);
        return rect;
      }
    }
    return null;
  }
}
