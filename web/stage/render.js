// SPDX-License-Identifier: MIT
// render.js: drawing the stage on a canvas, sharp at any devicePixelRatio, through the view
// transform of view.js. Every dancer's marks are told apart by shape and fill as well as colour, and
// carry its initials or number:
//   start: a hollow circle      end: a filled square      key formation: a filled triangle
//   pin: a diamond              the dancer at the time shown (between formations): a filled disc
// The formation being edited is drawn strong, with its links and the dancers' names beside the
// marks (names that would cover a mark or a name already drawn are left out); the other formations
// faint.
import { dancerColor, dancerLabel } from '../piece/dancers.js';
import { STAGE, formationsInOrder, placesOf } from '../piece/state.js';
import { channels, colorPixel, crowdColors, crowdLinks, writeCrowdFigure } from './crowd-figure.js';
import { CROWD_DANCERS, positionsAt, sampleTrajectories } from './curves.js';
import { PIN_RADIUS, markRadius } from './hit-test.js';
import { LabelPlacer } from './labels.js';
import { PixelLayer, rgba } from './pixels.js';

const DOTS_PER_TRAJECTORY = 5; // evenly spaced times, as the paper's figure 4 shows
const DOT_SPACING = 9; // CSS pixels: time dots closer than this on average would merge, fewer are drawn
// Above CROWD_DANCERS (curves.js) the piece is a crowd: its marks are unlabelled squares and its paths
// and links one-pixel lines, written straight into pixels (pixels.js; a canvas path per mark or of
// all the paths costs more than a frame at thousands), the ends and key formations' marks larger
// than the start's; names are still drawn beside them; no links are drawn at the time dots.
const FAINT = 0.5; // the opacity of formations other than the one being edited
const NAME_FONT = '12px system-ui, sans-serif';
const NAME_HEIGHT = 14;
const NAME_MAX_CHARACTERS = 24;
const LABEL_SIZE = 9; // CSS pixels, smaller for labels too wide for their mark
const INK = '#1d1d1f';
const STAGE_FILL = '#fbfaf7';

// WCAG relative luminance of a #rgb, #rgba, #rrggbb or #rrggbbaa colour.
function luminance(color) {
  const digits = color.length <= 5 ? [...color.slice(1, 4)].map((d) => d + d) : [color.slice(1, 3), color.slice(3, 5), color.slice(5, 7)];
  const [r, g, b] = digits.map((hex) => {
    const c = parseInt(hex, 16) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

// Black or white, whichever contrasts more with the fill.
const textColors = new Map();
export function textColorOn(color) {
  if (!textColors.has(color)) {
    const l = luminance(color);
    textColors.set(color, (l + 0.05) / 0.05 >= 1.05 / (l + 0.05) ? '#000000' : '#ffffff');
  }
  return textColors.get(color);
}

function shortName(name) {
  const characters = Array.from(name);
  return characters.length > NAME_MAX_CHARACTERS ? characters.slice(0, NAME_MAX_CHARACTERS - 1).join('') + '…' : name;
}

// A dancer's colour 85% of the way from the stage's: how its path is drawn; as CSS and as a pixel.
const pathColors = new Map();
function pathColor(color, { pixel = false } = {}) {
  if (!pathColors.has(color)) {
    const stage = channels(STAGE_FILL);
    const mixed = channels(color).map((c, k) => Math.round(stage[k] + (c - stage[k]) * 0.85));
    pathColors.set(color, { css: `rgb(${mixed.join(', ')})`, pixel: rgba(...mixed) });
  }
  return pathColors.get(color)[pixel ? 'pixel' : 'css'];
}

const DOT_PIXEL = rgba(0x33, 0x33, 0x33);
const FIGURE_LINKS = '#6f6f6f'; // the links of the dancers at the time shown

// Half the side of a crowd's square mark of `kind` in device pixels, r half the mark radius.
const crowdMarkHalf = (kind, r, ratio) => Math.max(1, Math.round((kind === 'start' ? r / 2 : r) * ratio));

// The dancers with a name, made once per list of dancers.
const namedIndices = new WeakMap();
function namedDancers(choreography) {
  if (!namedIndices.has(choreography.dancers)) namedIndices.set(choreography.dancers, choreography.dancers.flatMap(({ name }, i) => (name ? [i] : [])));
  return namedIndices.get(choreography.dancers);
}

export class StageView {
  constructor(canvas, view) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.view = view;
    this.ratio = 1;
    // What changes only with the result (the stage, the paths and their links) and what changes
    // only with the piece (the formations not being edited) are each drawn into a layer of their
    // own, and copied under every drawing: playback, hovering and selecting draw only what moves,
    // and a new result redraws only the paths.
    this.layers = ['paths', 'formations'].map((name) => {
      const layer = document.createElement('canvas');
      layer.id = `stage-${name}`;
      return { canvas: layer, context: layer.getContext('2d'), key: null };
    });
    this.pixels = new PixelLayer(document.createElement('canvas')); // a crowd's marks and paths
    this.nameWidths = new Map();
    this.figure = []; // the dancers' canvas points at the time shown, rewritten by each drawing
    this.drawnNames = []; // [{dancer, text, rect}] of the last drawing, for tests and measurements
    // What is drawn under everything (stage-units.js sets both): paintFloor(context, view) draws it,
    // `floor` is what it shows (a new value redraws it). Without, the plain stage rectangle.
    this.paintFloor = null;
    this.floor = null;
  }

  // Matches the canvas's backing store to its CSS size times devicePixelRatio.
  resize() {
    const { width, height } = this.canvas.getBoundingClientRect();
    const ratio = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(width * ratio));
    this.canvas.height = Math.max(1, Math.round(height * ratio));
    for (const layer of [...this.layers, this.pixels]) {
      layer.canvas.width = this.canvas.width;
      layer.canvas.height = this.canvas.height;
      layer.key = null;
    }
    this.ratio = ratio;
    this.view.resize(width, height);
  }

  // Makes ready, in a task before a drawing, what a crowd of n dancers is drawn with: the first
  // drawing of a crowd of 1000 took 14 to 29 ms so, 35 to 47 ms when it made them itself.
  prepare(n) {
    if (n > CROWD_DANCERS) this.reserveCrowd();
  }

  // Makes a crowd's pixel layer whatever the piece (Stage does it once the page is idle).
  reserveCrowd() {
    this.pixels.reserve();
  }

  // scene: {choreography, result (flat, or null), time, formation, selection (dancer indices),
  //         pin (the selected pin or null), hovered (a hit of hit-test.js or null),
  //         box ({x, y, width, height} in CSS pixels: a selection box being dragged, or null)}
  draw({ choreography, result, time, formation, selection, pin, hovered, box }) {
    const g = this.context;
    const n = choreography.start.length;
    const usable = result && result.n === n;
    const [paths, formations] = this.layers;
    this.drawLayer(paths, [usable ? result : null, choreography.links, choreography.dancers, this.floor], () => {
      if (this.paintFloor) this.paintFloor(this.context, this.view);
      else this.drawStage();
      if (!usable) return;
      const dots = this.dotsPerTrajectory(n);
      if (n > CROWD_DANCERS) {
        this.drawCrowdTrajectories(choreography, result, dots);
        return;
      }
      for (let k = 1; k <= dots; ++k) {
        const at = this.pointsAt(result, k / (dots + 1));
        this.drawLinks(choreography, (i) => at[i], '#cfcfcf', 1);
      }
      this.drawTrajectories(choreography, result, dots);
    });
    // The faint formations change with their own places and the dancers only: a drag in the
    // formation edited leaves them as they are.
    const faint = formationsInOrder(choreography).filter((f) => f !== formation);
    this.drawLayer(formations, [formation, choreography.dancers, ...faint.map((f) => placesOf(choreography, f))], () => {
      for (const f of faint) this.drawFormation(choreography, f, { strong: false, selected: new Set() });
    });
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    g.drawImage(paths.canvas, 0, 0);
    g.drawImage(formations.canvas, 0, 0);
    g.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    const selected = new Set(selection);
    if (hovered?.kind === 'mark' && hovered.dancer < n) this.drawRadius(choreography, hovered);
    if (hovered?.kind === 'trajectory' && hovered.dancer < n) this.drawGrabPoint(choreography, hovered);
    choreography.pins.forEach((p, k) => {
      if (p.dancer < n) this.drawPin(choreography, p, k === pin);
    });
    let named = []; // every dancer's canvas point, where its name goes
    if (formation !== null) {
      named = this.drawFormation(choreography, formation, { strong: true, selected });
    } else if (usable) {
      named = this.pointsAt(result, time, this.figure);
      this.drawMarks(choreography, 'figure', named, selected, FIGURE_LINKS);
    }
    this.drawNames(choreography, named);
    if (box) {
      g.fillStyle = 'rgba(48, 99, 142, 0.08)';
      g.strokeStyle = '#30638e';
      g.lineWidth = 1;
      g.setLineDash([4, 3]);
      g.fillRect(box.x, box.y, box.width, box.height);
      g.strokeRect(box.x, box.y, box.width, box.height);
      g.setLineDash([]);
    }
  }

  // Redraws a layer with `paint` when what it shows (`key`, with the view) has changed.
  drawLayer(layer, key, paint) {
    const { scale, offset, size } = this.view;
    const fullKey = [...key, scale, offset[0], offset[1], size[0], size[1]];
    if (layer.key?.length === fullKey.length && fullKey.every((value, k) => value === layer.key[k])) return;
    layer.key = fullKey;
    const main = this.context;
    this.context = layer.context;
    this.context.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    this.context.clearRect(0, 0, size[0], size[1]);
    paint();
    this.context = main;
  }

  drawStage() {
    const g = this.context;
    const [x0, y0] = this.view.toCanvas([0, 0]);
    const [x1, y1] = this.view.toCanvas([STAGE.width, STAGE.height]);
    g.fillStyle = STAGE_FILL;
    g.strokeStyle = '#d6d0c2';
    g.lineWidth = 1;
    g.fillRect(x0, y0, x1 - x0, y1 - y0);
    g.strokeRect(x0, y0, x1 - x0, y1 - y0);
  }

  // Every dancer's canvas point at `time`: [[x, y], ...], written into the points of `into` (the
  // drawings of playback reuse one list: thousands of points a drawing made no garbage).
  pointsAt(result, time, into = []) {
    const { n } = result;
    if (this.positions?.length !== 2 * n) this.positions = new Float64Array(2 * n);
    const flat = positionsAt(result.frames, n, time, result.times, this.positions);
    const { scale } = this.view;
    const [ox, oy] = this.view.offset;
    into.length = n;
    for (let i = 0; i < n; ++i) {
      const point = (into[i] ??= [0, 0]);
      point[0] = ox + flat[2 * i] * scale;
      point[1] = oy + flat[2 * i + 1] * scale;
    }
    return into;
  }

  drawLinks(choreography, pointOf, color, width) {
    const g = this.context;
    g.strokeStyle = color;
    g.lineWidth = width;
    g.beginPath();
    for (const [a, b] of choreography.links) {
      g.moveTo(...pointOf(a));
      g.lineTo(...pointOf(b));
    }
    g.stroke();
  }

  // How many time dots each path gets: five, fewer when the dots of all the paths would lie closer
  // than DOT_SPACING on average over the stage shown (a crowd), none when even one would.
  dotsPerTrajectory(n) {
    const { scale } = this.view;
    const area = STAGE.width * STAGE.height * scale * scale;
    return Math.min(DOTS_PER_TRAJECTORY, Math.floor(area / (n * DOT_SPACING * DOT_SPACING)));
  }

  // Every dancer's path in its colour, lightened towards the stage (not drawn translucent), one
  // stroke per colour, one pixel wide: a software renderer draws thin opaque lines several times
  // faster than wider ones (2 against 11 to 17 ms for a hundred paths). Then the dots of `dots`
  // evenly spaced times on each.
  drawTrajectories(choreography, result, dots) {
    const g = this.context;
    const { view } = this;
    const { points } = sampleTrajectories(result);
    const byColor = new Map();
    points.forEach((flat, i) => {
      const color = dancerColor(choreography, i);
      if (!byColor.has(color)) byColor.set(color, []);
      byColor.get(color).push(flat);
    });
    g.lineWidth = 1;
    // view.toCanvas written out: thousands of points, no array for each.
    const { scale } = view;
    const [ox, oy] = view.offset;
    for (const [color, paths] of byColor) {
      g.strokeStyle = pathColor(color);
      g.beginPath();
      for (const flat of paths) {
        g.moveTo(ox + flat[0] * scale, oy + flat[1] * scale);
        for (let s = 2; s < flat.length; s += 2) g.lineTo(ox + flat[s] * scale, oy + flat[s + 1] * scale);
      }
      g.stroke();
    }
    g.fillStyle = '#333';
    g.beginPath();
    for (let k = 1; k <= dots; ++k) {
      for (const [x, y] of this.pointsAt(result, k / (dots + 1))) {
        g.moveTo(x + 2, y);
        g.arc(x, y, 2, 0, 2 * Math.PI);
      }
    }
    g.fill();
  }

  // A crowd's paths and time dots, written into pixels and drawn onto the layer.
  drawCrowdTrajectories(choreography, result, dots) {
    const { points } = sampleTrajectories(result);
    const { scale } = this.view;
    const [ox, oy] = this.view.offset;
    const { ratio, pixels } = this;
    pixels.clear();
    points.forEach((flat, i) => {
      const color = pathColor(dancerColor(choreography, i), { pixel: true });
      let x = (ox + flat[0] * scale) * ratio;
      let y = (oy + flat[1] * scale) * ratio;
      for (let s = 2; s < flat.length; s += 2) {
        const nextX = (ox + flat[s] * scale) * ratio;
        const nextY = (oy + flat[s + 1] * scale) * ratio;
        pixels.line(x, y, nextX, nextY, color);
        x = nextX;
        y = nextY;
      }
    });
    const at = [];
    for (let k = 1; k <= dots; ++k) for (const [x, y] of this.pointsAt(result, k / (dots + 1), at)) pixels.square(x * ratio, y * ratio, Math.round(ratio), DOT_PIXEL);
    this.drawPixels();
  }

  // The pixel layer put and drawn over what the context holds.
  drawPixels() {
    const written = this.pixels.put();
    if (!written) return;
    const { x, y, width, height } = written;
    const g = this.context;
    g.save();
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.drawImage(this.pixels.canvas, x, y, width, height, x, y, width, height);
    g.restore();
  }

  // One formation's marks; the one being edited strong, with its links. Returns the marks' canvas
  // points.
  drawFormation(choreography, formation, { strong, selected }) {
    const g = this.context;
    const places = placesOf(choreography, formation).map((place) => this.view.toCanvas(place));
    const kind = formation === 'start' || formation === 'end' ? formation : 'key';
    g.globalAlpha = strong ? 1 : FAINT;
    this.drawMarks(choreography, kind, places, strong ? selected : new Set(), strong ? '#555' : null);
    g.globalAlpha = 1;
    return places;
  }

  // Every dancer's mark of `kind` at its canvas point, over the links between them in linkColor
  // (none when null): each with its label, or for a crowd as squares without labels over one-pixel
  // links, written into pixels (the selected ones ringed). Links two pixels wide between thousands of
  // dancers took a software renderer up to a second a drawing.
  drawMarks(choreography, kind, points, selected, linkColor = null) {
    if (points.length <= CROWD_DANCERS) {
      if (linkColor) this.drawLinks(choreography, (i) => points[i], linkColor, 2);
      points.forEach((point, i) => this.drawMark(choreography, kind, point, i, selected.has(i)));
      return;
    }
    const r = markRadius(this.view.scale) / 2;
    const { ratio, pixels } = this;
    if (this.devicePoints?.length !== 2 * points.length) this.devicePoints = new Float64Array(2 * points.length);
    points.forEach(([x, y], i) => {
      this.devicePoints[2 * i] = x * ratio;
      this.devicePoints[2 * i + 1] = y * ratio;
    });
    pixels.clear();
    writeCrowdFigure(pixels, {
      points: this.devicePoints,
      colors: crowdColors(choreography),
      links: crowdLinks(choreography),
      linkColor: linkColor === null ? null : colorPixel(linkColor),
      half: crowdMarkHalf(kind, r, ratio),
    });
    this.drawPixels();
    if (selected.size === 0) return;
    const g = this.context;
    g.strokeStyle = INK;
    g.lineWidth = 2;
    g.beginPath();
    for (const i of selected) {
      const [x, y] = points[i];
      g.moveTo(x + r + 3, y);
      g.arc(x, y, r + 3, 0, 2 * Math.PI);
    }
    g.stroke();
  }

  // A mark of `kind` ('start', 'end', 'key' or 'figure') at a canvas point, with the dancer's label.
  drawMark(choreography, kind, [x, y], i, isSelected) {
    const g = this.context;
    const color = dancerColor(choreography, i);
    const r = markRadius(this.view.scale);
    if (isSelected) {
      g.strokeStyle = INK;
      g.lineWidth = 2;
      g.beginPath();
      g.arc(x, y, r + 5, 0, 2 * Math.PI);
      g.stroke();
    }
    g.beginPath();
    let labelY = y;
    if (kind === 'start' || kind === 'figure') {
      g.arc(x, y, kind === 'start' ? r - 2 : r - 0.5, 0, 2 * Math.PI);
    } else if (kind === 'end') {
      g.rect(x - r + 1, y - r + 1, 2 * r - 2, 2 * r - 2);
    } else {
      // An upward triangle whose incircle (radius 0.8 r) is centred on the place, the label in it.
      const inradius = 0.8 * r;
      const side = 2 * Math.sqrt(3) * inradius;
      g.moveTo(x, y - 2 * inradius);
      g.lineTo(x + side / 2, y + inradius);
      g.lineTo(x - side / 2, y + inradius);
      g.closePath();
      labelY = y + 1;
    }
    if (kind === 'start') {
      g.fillStyle = '#ffffff';
      g.fill();
      g.strokeStyle = color;
      g.lineWidth = 3;
      g.stroke();
    } else {
      g.fillStyle = color;
      g.fill();
      g.strokeStyle = INK;
      g.lineWidth = 1;
      g.stroke();
    }
    const label = dancerLabel(choreography, i);
    // A bold digit is about 0.62 em wide.
    const size = Math.min(LABEL_SIZE, Math.floor(((2 * r - 3) / (0.62 * Math.max(label.length, 1))) * 2) / 2);
    g.fillStyle = kind === 'start' ? INK : textColorOn(color);
    g.font = `bold ${size}px system-ui, sans-serif`;
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(label, x, labelY);
    g.textAlign = 'start';
    g.textBaseline = 'alphabetic';
  }

  // Names beside their marks (places[i]: dancer i's canvas point), where they cover neither a mark
  // of the formation shown nor a name drawn before (labels.js); left out where there is no room.
  // A piece without names takes no mark into the placer: the marks of 10,000 unnamed dancers took
  // it 7 ms a drawing (Node, a busy machine), in every drawing of playback.
  drawNames(choreography, places) {
    const named = namedDancers(choreography).filter((i) => i < places.length);
    const drawn = [];
    this.drawnNames = drawn;
    if (named.length === 0) return;
    const g = this.context;
    g.font = NAME_FONT;
    g.textBaseline = 'middle';
    const placer = new LabelPlacer();
    const r = markRadius(this.view.scale);
    for (const point of places) placer.takeMark(point, r);
    const gap = r + 4;
    for (const i of named) {
      const text = shortName(choreography.dancers[i].name);
      if (!this.nameWidths.has(text)) this.nameWidths.set(text, g.measureText(text).width);
      const rect = placer.place(places[i], this.nameWidths.get(text), NAME_HEIGHT, gap);
      if (!rect) continue;
      g.fillStyle = 'rgba(251, 250, 247, 0.85)';
      g.fillRect(rect.x - 1, rect.y, rect.width + 2, rect.height);
      g.fillStyle = INK;
      g.fillText(text, rect.x, rect.y + NAME_HEIGHT / 2);
      drawn.push({ dancer: i, text, rect });
    }
    g.textBaseline = 'alphabetic';
  }

  // The kernel radius r around the hovered place: the neighbours that influence this dancer.
  drawRadius(choreography, { dancer, formation }) {
    const g = this.context;
    const [x, y] = this.view.toCanvas(placesOf(choreography, formation)[dancer]);
    g.strokeStyle = dancerColor(choreography, dancer);
    g.globalAlpha = 0.45;
    g.setLineDash([6, 5]);
    g.lineWidth = 1;
    g.beginPath();
    g.arc(x, y, choreography.settings.radius * this.view.scale, 0, 2 * Math.PI);
    g.stroke();
    g.setLineDash([]);
    g.globalAlpha = 1;
  }

  // Where pressing would grab the hovered path to pin it.
  drawGrabPoint(choreography, { dancer, at }) {
    const g = this.context;
    const [x, y] = this.view.toCanvas(at);
    g.strokeStyle = dancerColor(choreography, dancer);
    g.lineWidth = 2;
    g.beginPath();
    g.arc(x, y, 5, 0, 2 * Math.PI);
    g.stroke();
  }

  // A pin as a diamond at its place, in its dancer's colour.
  drawPin(choreography, pin, isSelected) {
    const g = this.context;
    const [x, y] = this.view.toCanvas(pin.at);
    const diamond = (r) => {
      g.beginPath();
      g.moveTo(x, y - r);
      g.lineTo(x + r, y);
      g.lineTo(x, y + r);
      g.lineTo(x - r, y);
      g.closePath();
    };
    if (isSelected) {
      g.strokeStyle = INK;
      g.lineWidth = 1;
      diamond(PIN_RADIUS + 5);
      g.stroke();
    }
    g.fillStyle = dancerColor(choreography, pin.dancer);
    g.strokeStyle = INK;
    g.lineWidth = 1.5;
    diamond(PIN_RADIUS);
    g.fill();
    g.stroke();
  }
}

