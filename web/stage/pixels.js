// SPDX-License-Identifier: MIT
// pixels.js: lines and squares written straight into an image's pixels, for crowds. A canvas path of
// a thousand dancers' paths (60,000 segments) takes a software renderer a tenth of a second or more
// to fill in; writing the same one-pixel lines into an ImageData takes a few milliseconds, and the
// result is copied onto the stage at once. Lines are not antialiased: at a crowd's density the paths
// read as a texture, and each pixel a line crosses is simply set to its colour.
//
// PixelLayer(canvas): the canvas the pixels are put on (sized by its owner, in device pixels).
// clear() empties the image (reserve() makes it ahead of time); line(x0, y0, x1, y1, color) and
// square(x, y, half, color) take device pixels and a colour from rgba(); put() puts the pixels on
// the canvas and returns the rectangle written since the clear ({x, y, width, height}, or null),
// the only part to be drawn with drawImage: a formation or a crowd in motion often covers a small
// part of the stage, and a copy of the whole canvas costs a software renderer milliseconds.

// A colour as one 32-bit pixel of an ImageData (bytes r, g, b, a in memory order).
export function rgba(r, g, b, a = 255) {
  return new Uint32Array(Uint8ClampedArray.of(r, g, b, a).buffer)[0];
}

const FIXED = 1 << 16;

export class PixelLayer {
  constructor(canvas) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.image = null;
  }

  clear() {
    if (!this.reserve() && this.dirty) {
      const { width } = this.image;
      const { x, y, width: w, height: h } = this.dirty;
      for (let row = y; row < y + h; ++row) this.pixels.fill(0, row * width + x, row * width + x + w);
    }
    this.bounds = [Infinity, Infinity, -Infinity, -Infinity];
    this.dirty = null;
  }

  // Makes an empty image of the canvas's size, unless there is one, and returns whether it did. Its
  // memory is written once and the canvas given its own pixels: on this machine a new image's first
  // writes cost 6 ms at 900 x 700 (each page of its memory is mapped at its first write) and the
  // first putImageData on a canvas 15 ms, which a crowd's first drawing does not pay when this runs
  // in a task before it.
  reserve() {
    const { width, height } = this.canvas;
    if (this.image?.width === width && this.image.height === height) return false;
    this.image = this.context.createImageData(width, height);
    this.pixels = new Uint32Array(this.image.data.buffer);
    this.pixels.fill(0);
    this.context.putImageData(this.image, 0, 0, 0, 0, 1, 1);
    this.dirty = null;
    return true;
  }

  touch(x0, y0, x1, y1) {
    const b = this.bounds;
    b[0] = Math.min(b[0], x0);
    b[1] = Math.min(b[1], y0);
    b[2] = Math.max(b[2], x1);
    b[3] = Math.max(b[3], y1);
  }

  // A one-pixel line by steps along its longer axis (a digital differential analyser), only over
  // the steps whose point can lie in the image: a crowd's links cross the stage, and zoomed in most
  // of a path lies outside the canvas.
  line(x0, y0, x1, y1, color) {
    const { width, height } = this.image;
    const steps = Math.ceil(Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0)));
    if (!Number.isFinite(steps)) return;
    const dx = steps > 0 ? (x1 - x0) / steps : 0;
    const dy = steps > 0 ? (y1 - y0) / steps : 0;
    let from = 0;
    let to = steps;
    // The steps k with 0 <= x0 + k dx < width, and as much for y, a step wider each way (rounding).
    if (dx === 0) {
      if (!(x0 >= 0 && x0 < width)) return;
    } else {
      const a = -x0 / dx;
      const b = (width - x0) / dx;
      from = Math.max(from, Math.floor(Math.min(a, b)) - 1);
      to = Math.min(to, Math.ceil(Math.max(a, b)) + 1);
    }
    if (dy === 0) {
      if (!(y0 >= 0 && y0 < height)) return;
    } else {
      const a = -y0 / dy;
      const b = (height - y0) / dy;
      from = Math.max(from, Math.floor(Math.min(a, b)) - 1);
      to = Math.min(to, Math.ceil(Math.max(a, b)) + 1);
    }
    if (from > to) return;
    this.touch(Math.floor(Math.min(x0, x1)) - 1, Math.floor(Math.min(y0, y1)) - 1, Math.floor(Math.max(x0, x1)) + 1, Math.floor(Math.max(y0, y1)) + 1);
    // The point in fixed point (16 bits of fraction): thousands of links cross the stage in every
    // drawing of a crowd, and integer steps took half the time or less of steps in floating point
    // (10,000 lines across the stage in Node: 6 to 14 ms against 8 to 16). Within the steps kept
    // the coordinates are a few thousand pixels at most.
    const { pixels } = this;
    let x = Math.round((x0 + from * dx) * FIXED);
    let y = Math.round((y0 + from * dy) * FIXED);
    const stepX = Math.round(dx * FIXED);
    const stepY = Math.round(dy * FIXED);
    for (let k = from; k <= to; ++k, x += stepX, y += stepY) {
      const px = x >> 16;
      const py = y >> 16;
      if (px >>> 0 < width && py >>> 0 < height) pixels[py * width + px] = color;
    }
  }

  // A filled square of side 2 * half + 1 pixels about (x, y). Pixel by pixel: for rows this short
  // (a crowd's marks) a loop is twice as fast as a fill() per row.
  square(x, y, half, color) {
    const { width, height } = this.image;
    const { pixels } = this;
    const cx = Math.floor(x);
    const cy = Math.floor(y);
    const left = Math.max(cx - half, 0);
    const right = Math.min(cx + half, width - 1);
    this.touch(cx - half, cy - half, cx + half, cy + half);
    for (let py = Math.max(cy - half, 0); py <= Math.min(cy + half, height - 1); ++py) {
      const row = py * width;
      for (let p = row + left; p <= row + right; ++p) pixels[p] = color;
    }
  }

  put() {
    const { width, height } = this.image;
    const [left, top] = [Math.max(this.bounds[0], 0), Math.max(this.bounds[1], 0)];
    const [right, bottom] = [Math.min(this.bounds[2], width - 1), Math.min(this.bounds[3], height - 1)];
    if (right < left || bottom < top) return null;
    this.dirty = { x: left, y: top, width: right - left + 1, height: bottom - top + 1 };
    const { x, y, width: w, height: h } = this.dirty;
    this.context.putImageData(this.image, 0, 0, x, y, w, h);
    return this.dirty;
  }
}
