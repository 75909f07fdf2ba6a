// SPDX-License-Identifier: MIT
// crowd-figure.js: a crowd's dancers as render.js draws them, written into pixels (pixels.js): the
// links between them one pixel wide, then a square mark in each dancer's colour, from typed lists
// of places, colours and links made once per piece. No DOM.
import { dancerColor } from '../piece/dancers.js';
import { rgba } from './pixels.js';

// The red, green and blue (0..255) of a #rgb, #rgba, #rrggbb or #rrggbbaa colour.
export const channels = (hex) => (hex.length <= 5 ? [...hex.slice(1, 4)].map((d) => parseInt(d + d, 16)) : [1, 3, 5].map((k) => parseInt(hex.slice(k, k + 2), 16)));

// A #rgb, #rgba, #rrggbb or #rrggbbaa colour as one pixel.
const pixelsOfColor = new Map();
export function colorPixel(color) {
  if (!pixelsOfColor.has(color)) pixelsOfColor.set(color, rgba(...channels(color)));
  return pixelsOfColor.get(color);
}

// Each dancer's mark colour as a pixel (Uint32Array), made once per list of dancers.
const dancerPixels = new WeakMap();
export function crowdColors(choreography) {
  if (!dancerPixels.has(choreography.dancers)) {
    const n = choreography.start.length;
    dancerPixels.set(choreography.dancers, Uint32Array.from({ length: n }, (_, i) => colorPixel(dancerColor(choreography, i))));
  }
  return dancerPixels.get(choreography.dancers);
}

// The links as pairs of dancer indices (Int32Array), made once per list of links.
const linkPairs = new WeakMap();
export function crowdLinks(choreography) {
  if (!linkPairs.has(choreography.links)) linkPairs.set(choreography.links, Int32Array.from(choreography.links.flat()));
  return linkPairs.get(choreography.links);
}

// Writes the figure into `pixels` (a PixelLayer, cleared by the caller): points holds each dancer's
// place in device pixels (x, y pairs); links (pairs of indices) drawn in linkColor (a pixel) unless
// it is null, then a square of side 2 half + 1 in colors[i] at each place.
export function writeCrowdFigure(pixels, { points, colors, links, linkColor, half }) {
  if (linkColor !== null) {
    for (let k = 0; k < links.length; k += 2) {
      const a = 2 * links[k];
      const b = 2 * links[k + 1];
      pixels.line(points[a], points[a + 1], points[b], points[b + 1], linkColor);
    }
  }
  for (let i = 0; i < colors.length; ++i) pixels.square(points[2 * i], points[2 * i + 1], half, colors[i]);
}
