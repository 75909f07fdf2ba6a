// exports.js: the piece out of the app, from the paths drawn: a CSV of every dancer's place at every
// count; SVG and PNG pictures of the stage with the paths, start circles and end squares at print
// quality; a printable cue sheet per dancer (where to be at each formation and count, across from
// the centre line and from the front, with the path drawn small; print CSS puts one dancer a page).
// Names reach the page as text only.
import { positionAt, sampleTrajectories } from './curves.js';
import { dancerColor, dancerName } from './dancers.js';
import { downloadBlob } from './files.js';
import { formationTime, formationsInOrder } from './state.js';
import { paintStage, stageBox } from './stage-units.js';
import { countAt, countLabel, secondsAt, timingOf } from './timing.js';

const SVG_NS = 'http://www.w3.org/2000/svg';
const PNG_WIDTH = 3000; // pixels: about 10 inches at 300 dpi

// A place in stage units (m or ft) from the centre line (positive to the right as drawn) and from the
// audience's edge (the front; the bottom edge when there is no audience side).
export function stagePlace(stage, [x, y]) {
  const box = stageBox(stage);
  const s = stage.scale;
  const centre = [(box.left + box.right) / 2, (box.top + box.bottom) / 2];
  switch (stage.audience) {
    case 'top': return { across: (x - centre[0]) / s, fromFront: (y - box.top) / s };
    case 'left': return { across: (y - centre[1]) / s, fromFront: (x - box.left) / s };
    case 'right': return { across: (y - centre[1]) / s, fromFront: (box.right - x) / s };
    default: return { across: (x - centre[0]) / s, fromFront: (box.bottom - y) / s };
  }
}

// A CSV field: quoted, quotes doubled, and text a spreadsheet would run as a formula made text.
function csvField(value) {
  const text = String(value);
  const safe = /^[=+\-@\t\r]/u.test(text) ? `'${text}` : text;
  return `"${safe.replace(/"/gu, '""')}"`;
}

const round = (x, digits = 3) => Number(x.toFixed(digits));

// Every dancer's place at every count, 1 to counts + 1: n x (counts + 1) rows under a header.
export function placesCsv(choreography, result, stage) {
  const timing = timingOf(choreography);
  const { unit } = stage;
  const rows = [['dancer', 'name', 'count', 'eight', 'seconds', `across_${unit}`, `from_front_${unit}`, 'x', 'y']];
  for (let i = 0; i < choreography.start.length; ++i) {
    for (let count = 1; count <= timing.counts + 1; ++count) {
      const t = (count - 1) / timing.counts;
      const at = positionAt(result.frames, result.n, i, t, result.times);
      const { across, fromFront } = stagePlace(stage, at);
      rows.push([i + 1, dancerName(choreography, i), count, countLabel(count), round(secondsAt(timing, t)), round(across), round(fromFront), at[0], at[1]]);
    }
  }
  const [header, ...places] = rows;
  return [header.join(','), ...places.map((row) => row.map((value, k) => (k === 1 || k === 3 ? csvField(value) : String(value))).join(','))].join('\n') + '\n';
}

// The stage with the paths as an SVG element, in file units (its viewBox the stage and the paths).
export function stageSvg(choreography, result, stage) {
  const box = stageBox(stage);
  const { points } = sampleTrajectories(result);
  const margin = 0.5 * stage.scale;
  const svg = document.createElementNS(SVG_NS, 'svg');
  const make = (name, attributes, parent = svg) => {
    const element = document.createElementNS(SVG_NS, name);
    for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, String(value));
    parent.append(element);
    return element;
  };
  const width = box.right - box.left + 2 * margin;
  const height = box.bottom - box.top + 2 * margin;
  svg.setAttribute('xmlns', SVG_NS);
  svg.setAttribute('viewBox', `${box.left - margin} ${box.top - margin} ${width} ${height}`);
  svg.setAttribute('width', `${round(width / stage.scale, 2)}${stage.unit === 'ft' ? 'in' : 'cm'}`);
  svg.setAttribute('height', `${round(height / stage.scale, 2)}${stage.unit === 'ft' ? 'in' : 'cm'}`);
  make('rect', { x: box.left, y: box.top, width: box.right - box.left, height: box.bottom - box.top, fill: '#fbfaf7', stroke: '#b9b1a0', 'stroke-width': stage.scale * 0.03 });
  const centre = (box.left + box.right) / 2;
  make('line', { x1: centre, y1: box.top, x2: centre, y2: box.bottom, stroke: '#9a8f78', 'stroke-dasharray': `${stage.scale * 0.2} ${stage.scale * 0.1}`, 'stroke-width': stage.scale * 0.02 });
  const stroke = stage.scale * 0.04;
  const markSize = stage.scale * 0.15;
  points.forEach((flat, i) => {
    const color = dancerColor(choreography, i);
    const path = [];
    for (let k = 0; k < flat.length; k += 2) path.push(`${round(flat[k], 4)},${round(flat[k + 1], 4)}`);
    const line = make('polyline', { class: 'path', points: path.join(' '), fill: 'none', stroke: color, 'stroke-width': stroke });
    make('title', {}, line).textContent = dancerName(choreography, i);
    const [sx, sy] = choreography.start[i];
    const [ex, ey] = choreography.end[i];
    make('circle', { class: 'start', cx: sx, cy: sy, r: markSize, fill: 'none', stroke: color, 'stroke-width': stroke });
    make('rect', { class: 'end', x: ex - markSize, y: ey - markSize, width: 2 * markSize, height: 2 * markSize, fill: color });
  });
  return svg;
}

// The stage with the paths drawn onto a canvas PNG_WIDTH pixels wide.
export function stagePng(choreography, result, stage) {
  const box = stageBox(stage);
  const margin = 0.5 * stage.scale;
  const scale = PNG_WIDTH / (box.right - box.left + 2 * margin);
  const canvas = document.createElement('canvas');
  canvas.width = PNG_WIDTH;
  canvas.height = Math.round((box.bottom - box.top + 2 * margin) * scale);
  const view = { scale, toCanvas: ([x, y]) => [(x - box.left + margin) * scale, (y - box.top + margin) * scale] };
  const g = canvas.getContext('2d');
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, canvas.width, canvas.height);
  paintStage(g, view, stage);
  const { points } = sampleTrajectories(result);
  g.lineWidth = Math.max(2, PNG_WIDTH / 1000);
  points.forEach((flat, i) => {
    g.strokeStyle = dancerColor(choreography, i);
    g.beginPath();
    for (let k = 0; k < flat.length; k += 2) {
      const [x, y] = view.toCanvas([flat[k], flat[k + 1]]);
      if (k === 0) g.moveTo(x, y);
      else g.lineTo(x, y);
    }
    g.stroke();
  });
  return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
}

// One article per dancer: the places at each formation, and the path drawn small.
export function cueSheets(container, choreography, result, stage) {
  const timing = timingOf(choreography);
  const unit = stage.unit;
  const articles = choreography.start.map((_, i) => {
    const article = document.createElement('article');
    article.className = 'cue-sheet';
    const heading = document.createElement('h2');
    heading.textContent = `${dancerName(choreography, i)} (dancer ${i + 1})`;
    const table = document.createElement('table');
    const head = table.createTHead().insertRow();
    for (const title of ['Formation', 'Count', 'Seconds', `Across (${unit}, + right)`, `From the front (${unit})`]) {
      const cell = document.createElement('th');
      cell.textContent = title;
      head.append(cell);
    }
    const body = table.createTBody();
    formationsInOrder(choreography).forEach((formation) => {
      const t = formationTime(choreography, formation);
      const at = positionAt(result.frames, result.n, i, t, result.times);
      const { across, fromFront } = stagePlace(stage, at);
      const name = formation === 'start' ? 'Start' : formation === 'end' ? 'End' : `Formation ${formation + 1}`;
      const row = body.insertRow();
      for (const value of [name, countLabel(countAt(timing, t)), secondsAt(timing, t).toFixed(1), across.toFixed(2), fromFront.toFixed(2)]) row.insertCell().textContent = value;
    });
    const picture = stageSvg({ ...choreography, start: [choreography.start[i]], end: [choreography.end[i]], dancers: [choreography.dancers[i]] }, onlyDancer(result, i), stage);
    picture.setAttribute('class', 'cue-path');
    picture.removeAttribute('width');
    picture.removeAttribute('height');
    article.append(heading, table, picture);
    return article;
  });
  container.replaceChildren(...articles);
}

// The result with dancer i alone.
function onlyDancer(result, i) {
  const count = result.frames.length / (2 * result.n);
  const frames = new Float64Array(2 * count);
  for (let k = 0; k < count; ++k) {
    frames[2 * k] = result.frames[2 * (k * result.n + i)];
    frames[2 * k + 1] = result.frames[2 * (k * result.n + i) + 1];
  }
  return { ...result, n: 1, frames };
}

// The name an export of the piece shown is saved under, before its suffix: the piece's title, its
// letters and digits joined by hyphens.
export const exportBaseName = () =>
  (document.getElementById('piece')?.textContent || 'piece').replace(/\.json$/u, '').replace(/[^\p{L}\p{N}]+/gu, '-').slice(0, 60);

export function attachExports(elements, editor, stage, floor) {
  const { exportCsv, exportSvg, exportPng, exportCues, cueSheets: container } = elements;

  // The drawn result and the stage, or null with a message when the paths are not computed yet.
  function ready() {
    const result = stage.usableResult;
    const floorStage = floor();
    if (!result || !floorStage) {
      editor.warn('The paths are still being computed: try again in a moment.');
      return null;
    }
    return { result, floorStage };
  }

  exportCsv.addEventListener('click', () => {
    const got = ready();
    if (!got) return;
    downloadBlob(new Blob([placesCsv(editor.choreography, got.result, got.floorStage)], { type: 'text/csv' }), `${exportBaseName()}-places.csv`);
    editor.say('Saved every dancer’s place at every count as a CSV file.');
  });
  exportSvg.addEventListener('click', () => {
    const got = ready();
    if (!got) return;
    const text = new XMLSerializer().serializeToString(stageSvg(editor.choreography, got.result, got.floorStage));
    downloadBlob(new Blob([text], { type: 'image/svg+xml' }), `${exportBaseName()}.svg`);
    editor.say('Saved the stage and the paths as an SVG picture.');
  });
  exportPng.addEventListener('click', async () => {
    const got = ready();
    if (!got) return;
    const png = await stagePng(editor.choreography, got.result, got.floorStage);
    // toBlob gives null when the browser cannot encode the picture (out of memory).
    if (!png) {
      editor.warn('The PNG picture could not be made: try the SVG one.');
      return;
    }
    downloadBlob(png, `${exportBaseName()}.png`);
    editor.say(`Saved the stage and the paths as a PNG picture, ${PNG_WIDTH} pixels wide.`);
  });
  exportCues.addEventListener('click', () => {
    const got = ready();
    if (!got) return;
    cueSheets(container, editor.choreography, got.result, got.floorStage);
    editor.say(`Cue sheets for ${editor.dancerCount} dancers: printing puts one on each page.`);
    window.print();
  });
}
