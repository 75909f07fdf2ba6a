// crowd-worker.js: a crowd's dancers at a time, written into pixels away from the page's thread
// (crowd-painter.js), with the same code as the page's own drawing (crowd-figure.js).
//
// Receives {piece: {frames, times, n, colors, links}} (the result drawn: flat frames, each frame's
// time or null, the dancers' mark colours and the links as crowd-figure.js takes them), then
// {paint: {id, time, scale, offset, width, height, ratio, half, linkColor, pixels?, written?}}: the
// dancers at `time` through the view (canvas point = offset + place * scale, device pixels = ratio x
// canvas point) into an image width x height device pixels: `pixels` an ArrayBuffer of an earlier
// answer, to be reused, whose part `written` is cleared first. Answers {id, time, pixels (the
// ArrayBuffer, transferred), rect (the part written, {x, y, width, height}, or null)}. Putting the
// pixels on a canvas is left to the page: an OffscreenCanvas's putImageData took 40 ms and more in a
// worker of the software renderer. {fault: 'throw'} makes it fail, for the tests.
import { positionsAt } from './curves.js';
import { writeCrowdFigure } from './crowd-figure.js';
import { PixelBuffer } from './pixels.js';

let piece = null;
let places = null;
let points = null;

function paint({ id, time, scale, offset, width, height, ratio, half, linkColor, pixels, written }) {
  const reused = pixels?.byteLength === 4 * width * height;
  const image = reused ? new PixelBuffer(width, height, new Uint32Array(pixels), written) : new PixelBuffer(width, height);
  const { frames, times, n, colors, links } = piece;
  if (places?.length !== 2 * n) [places, points] = [new Float64Array(2 * n), new Float64Array(2 * n)];
  positionsAt(frames, n, time, times, places);
  // As the page's drawing computes them: the canvas point, then its device pixels.
  for (let i = 0; i < n; ++i) {
    points[2 * i] = (offset[0] + places[2 * i] * scale) * ratio;
    points[2 * i + 1] = (offset[1] + places[2 * i + 1] * scale) * ratio;
  }
  image.clear();
  writeCrowdFigure(image, { points, colors, links, linkColor, half });
  const rect = image.written();
  self.postMessage({ id, time, pixels: image.pixels.buffer, rect }, [image.pixels.buffer]);
}

self.onmessage = ({ data }) => {
  if (data.fault === 'throw') throw new Error('a failure forced by a test');
  if (data.piece) piece = data.piece;
  if (data.paint) paint(data.paint);
};
