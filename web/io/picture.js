// SPDX-License-Identifier: MIT
// picture.js: the piece as a picture a person can use, drawn through a pen (pen.js), so that the
// PNG (a canvas) and the SVG (plain elements) show the same: the piece's title; the stage's floor
// (grid, centre line, audience side, a field's lines); every path; every mark (start: a hollow
// circle, end: a filled square, key formation: a triangle, pin: a diamond) with the dancer's
// initials or number in it, and the name beside the start and end marks wherever it covers no mark
// and no other name (labels.js); nothing cut off (the picture holds the stage, every place and every
// path); and below, a legend of the marks and of every dancer (colour, initials or number, name).
// A dancer whose initials another also has is numbered in the picture instead.
import { dancerColor, dancerLabel, dancerName } from '../piece/dancers.js';
import { describeStage, paintFloor, stageBox } from '../piece/stage-units.js';
import { sampleTrajectories } from '../stage/curves.js';
import { LabelPlacer } from '../stage/labels.js';
import { FONT_FAMILY } from '../stage/pen.js';
import { textColorOn } from '../stage/render.js';
import { placesBox } from '../stage/view.js';

const INK = '#1d1d1f';
const PAPER = '#ffffff';
const NAME_BACK = 'rgba(255, 255, 255, 0.85)';

// Sizes in the picture's pixels for a picture of 1000 pixels (a wider one scales them).
const BASE_WIDTH = 1000;
const MARK_RADIUS = 7;
const LABEL_SIZE = 6;
const NAME_SIZE = 9;
const TITLE_SIZE = 16;
const MARGIN = 40;
const LEGEND_ROW = 16;
const LEGEND_COLUMN = 190;

// Every dancer's label in the picture: its initials or number, a number where two share initials.
export function pictureLabels(choreography) {
  const labels = choreography.start.map((_, i) => dancerLabel(choreography, i));
  const counts = new Map();
  for (const label of labels) counts.set(label, (counts.get(label) ?? 0) + 1);
  return labels.map((label, i) => (counts.get(label) > 1 ? String(i + 1) : label));
}

let measuring = null;
function textWidth(text, size, weight = 'normal') {
  measuring ??= document.createElement('canvas').getContext('2d');
  measuring.font = `${weight} ${size}px ${FONT_FAMILY}`;
  return measuring.measureText(text).width;
}

// The text cut (with an ellipsis) to `room` pixels at `size`.
function fitted(text, size, room) {
  if (textWidth(text, size) <= room) return text;
  const characters = Array.from(text);
  while (characters.length > 1 && textWidth(`${characters.join('')}…`, size) > room) characters.pop();
  return `${characters.join('')}…`;
}

// Where everything goes in a picture `width` pixels wide: {width, height, k (the size of a base
// pixel), view (file units to the picture: toCanvas, scale, textScale, lineScale), legendTop, paths}.
export function pictureLayout(choreography, result, stage, width) {
  const k = width / BASE_WIDTH;
  const { points } = sampleTrajectories(result);
  const box = placesBox(choreography, { ...stageBox(stage) });
  for (const flat of points) {
    for (let s = 0; s < flat.length; s += 2) {
      box.left = Math.min(box.left, flat[s]);
      box.right = Math.max(box.right, flat[s]);
      box.top = Math.min(box.top, flat[s + 1]);
      box.bottom = Math.max(box.bottom, flat[s + 1]);
    }
  }
  const margin = MARGIN * k;
  const top = margin + TITLE_SIZE * 1.6 * k;
  const scale = (width - 2 * margin) / Math.max(box.right - box.left, 1e-9);
  const floorHeight = (box.bottom - box.top) * scale;
  const view = {
    scale,
    textScale: k,
    lineScale: k,
    toCanvas: ([x, y]) => [margin + (x - box.left) * scale, top + (y - box.top) * scale],
  };
  const legendTop = top + floorHeight + margin;
  const columns = Math.max(1, Math.floor((width - 2 * margin) / (LEGEND_COLUMN * k)));
  const rows = Math.ceil(choreography.start.length / columns);
  const height = Math.ceil(legendTop + (2 + rows) * LEGEND_ROW * k + margin);
  return { width, height, k, margin, view, legendTop, columns, points };
}

// One mark of `kind` at picture point (x, y), of radius r; `name` its class in the SVG (the kind,
// or the legend's).
function drawMark(pen, kind, [x, y], r, color, label, k, name = kind) {
  const outline = { stroke: INK, width: 0.8 * k };
  if (kind === 'start') pen.circle(x, y, r - 1.2 * k, { fill: PAPER, stroke: color, width: 2.4 * k }, name);
  else if (kind === 'end') pen.rect(x - r + k, y - r + k, 2 * r - 2 * k, 2 * r - 2 * k, { fill: color, ...outline }, name);
  else if (kind === 'key') {
    const inradius = 0.8 * r;
    const side = 2 * Math.sqrt(3) * inradius;
    pen.polygon([[x, y - 2 * inradius], [x + side / 2, y + inradius], [x - side / 2, y + inradius]], { fill: color, ...outline }, name);
  } else {
    pen.polygon([[x, y - r], [x + r, y], [x, y + r], [x - r, y]], { fill: color, ...outline }, name);
    return;
  }
  if (!label) return;
  const size = Math.min(LABEL_SIZE * k, (2 * r - 4 * k) / (0.7 * Math.max(label.length, 1)));
  pen.text(x, kind === 'key' ? y + k : y, label, { size, weight: 'bold', fill: kind === 'start' ? INK : textColorOn(color), anchor: 'middle', baseline: 'middle' }, name === kind ? `label ${kind}-label` : `${name}-label`);
}

// Draws the picture through `pen` (pen.js) with the layout of pictureLayout.
export function drawPicture(pen, choreography, result, stage, layout) {
  const { width, height, k, margin, view, legendTop, columns, points } = layout;
  const n = choreography.start.length;
  const labels = pictureLabels(choreography);
  const colors = choreography.start.map((_, i) => dancerColor(choreography, i));
  pen.rect(0, 0, width, height, { fill: PAPER }, 'paper');
  const title = choreography.title || 'Untitled piece';
  pen.text(margin, margin, title, { size: TITLE_SIZE * k, weight: 'bold', fill: INK, baseline: 'top' }, 'title');
  pen.text(width - margin, margin, `${n} ${n === 1 ? 'dancer' : 'dancers'} · ${describeStage(stage)}`, { size: NAME_SIZE * k, fill: INK, anchor: 'end', baseline: 'top' }, 'subtitle');
  paintFloor(pen, view, stage);

  pen.group('paths', () => {
    points.forEach((flat, i) => {
      const line = [];
      for (let s = 0; s < flat.length; s += 2) line.push(view.toCanvas([flat[s], flat[s + 1]]));
      pen.polyline(line, { stroke: colors[i], width: 1.5 * k }, 'path');
    });
  });

  const r = MARK_RADIUS * k;
  const placer = new LabelPlacer(64 * k);
  const marks = [];
  choreography.start.forEach((place, i) => marks.push({ kind: 'start', i, at: view.toCanvas(place) }));
  (choreography.formations ?? []).forEach((formation) => formation.at.forEach((place, i) => marks.push({ kind: 'key', i, at: view.toCanvas(place) })));
  choreography.end.forEach((place, i) => marks.push({ kind: 'end', i, at: view.toCanvas(place) }));
  choreography.pins.forEach((pin) => marks.push({ kind: 'pin', i: pin.dancer, at: view.toCanvas(pin.at) }));
  for (const { at } of marks) placer.takeMark(at, r);
  pen.group('marks', () => {
    for (const { kind, i, at } of marks) drawMark(pen, kind, at, kind === 'pin' ? 0.75 * r : r, colors[i], labels[i], k);
  });

  // Names beside the start and the end marks, where there is room.
  const size = NAME_SIZE * k;
  pen.group('names', () => {
    for (const kind of ['start', 'end']) {
      for (const { i, at } of marks.filter((mark) => mark.kind === kind)) {
        const name = choreography.dancers[i]?.name;
        if (!name) continue;
        const rect = placer.place(at, textWidth(name, size), size * 1.3, r + 2 * k);
        if (!rect) continue;
        pen.rect(rect.x - k, rect.y, rect.width + 2 * k, rect.height, { fill: NAME_BACK }, 'name-back');
        pen.text(rect.x, rect.y + rect.height / 2, name, { size, fill: INK, baseline: 'middle' }, 'name');
      }
    }
  });

  // The legend: the marks, then every dancer.
  pen.group('legend', () => {
    const row = LEGEND_ROW * k;
    let x = margin;
    const y = legendTop + row / 2;
    for (const [kind, words] of [['start', 'start'], ['end', 'end'], ['key', 'key formation'], ['pin', 'pin']]) {
      drawMark(pen, kind, [x + r, y], kind === 'pin' ? 0.75 * r : r, '#666666', '', k, 'legend-mark');
      pen.text(x + 2 * r + 4 * k, y, words, { size, fill: INK, baseline: 'middle' }, 'legend-key');
      x += 2 * r + 12 * k + textWidth(words, size);
    }
    pen.text(x + 12 * k, y, 'Names and initials of the dancers:', { size, fill: INK, baseline: 'middle' }, 'legend-key');
    for (let i = 0; i < n; ++i) {
      const column = i % columns;
      const line = Math.floor(i / columns);
      const at = [margin + column * LEGEND_COLUMN * k + r, legendTop + (2 + line) * row];
      drawMark(pen, 'end', at, r, colors[i], labels[i], k, 'legend-mark');
      pen.text(at[0] + r + 5 * k, at[1], fitted(dancerName(choreography, i), size, (LEGEND_COLUMN - 10) * k - 2 * r), { size, fill: INK, baseline: 'middle' }, 'legend-name');
    }
  });
}
