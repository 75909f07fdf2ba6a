// SPDX-License-Identifier: MIT
// exports.js: the piece out of the app, from the paths drawn: a CSV of every dancer's place at every
// count (also in a performer's words: stage left or right, the area of the stage); SVG and PNG
// pictures of the piece at print quality (picture.js); a printable cue sheet per dancer (where to be
// at each formation and count, across from the centre line and from the front, with its path drawn
// small on the stage, the audience's side marked; print CSS puts one dancer a page).
// Names reach the page as text only.
import { dancerName } from '../piece/dancers.js';
import { stageBox } from '../piece/stage-units.js';
import { areaWords, sideWords } from '../piece/stage-words.js';
import { formationTime, formationsInOrder } from '../piece/state.js';
import { countAt, countLabel, secondsAt, timingOf } from '../piece/timing.js';
import { positionAt } from '../stage/curves.js';
import { CanvasPen, SvgPen } from '../stage/pen.js';
import { baseNameFor, downloadBlob } from './files.js';
import { drawPicture, pictureLayout } from './picture.js';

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
  const rows = [['dancer', 'name', 'count', 'eight', 'seconds', `across_${unit}`, `from_front_${unit}`, 'side', 'area', 'x', 'y']];
  for (let i = 0; i < choreography.start.length; ++i) {
    for (let count = 1; count <= timing.counts + 1; ++count) {
      const t = (count - 1) / timing.counts;
      const at = positionAt(result.frames, result.n, i, t, result.times);
      const { across, fromFront } = stagePlace(stage, at);
      rows.push([i + 1, dancerName(choreography, i), count, countLabel(count), round(secondsAt(timing, t)), round(across), round(fromFront), sideWords(stage, at), areaWords(stage, at), at[0], at[1]]);
    }
  }
  const [header, ...places] = rows;
  const text = new Set([1, 3, 7, 8]);
  return [header.join(','), ...places.map((row) => row.map((value, k) => (text.has(k) ? csvField(value) : String(value))).join(','))].join('\n') + '\n';
}

// The picture of the piece (picture.js) as an SVG element, PNG_WIDTH user units wide (its pixels
// as the PNG's), sized for print at 25 cm across.
export function stageSvg(choreography, result, stage, width = PNG_WIDTH) {
  const layout = pictureLayout(choreography, result, stage, width);
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('xmlns', SVG_NS);
  svg.setAttribute('viewBox', `0 0 ${layout.width} ${layout.height}`);
  svg.setAttribute('width', '25cm');
  svg.setAttribute('height', `${round((25 * layout.height) / layout.width, 2)}cm`);
  const title = document.createElementNS(SVG_NS, 'title');
  title.textContent = choreography.title || 'Untitled piece';
  svg.append(title);
  drawPicture(new SvgPen(svg), choreography, result, stage, layout);
  return svg;
}

// The SVG picture as a file's text: an XML declaration, then the element.
export const svgText = (svg) => `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(svg)}\n`;

// The picture of the piece drawn onto a canvas PNG_WIDTH pixels wide, as a PNG blob (null when the
// browser cannot encode it).
export function stagePng(choreography, result, stage) {
  const layout = pictureLayout(choreography, result, stage, PNG_WIDTH);
  const canvas = document.createElement('canvas');
  canvas.width = layout.width;
  canvas.height = layout.height;
  drawPicture(new CanvasPen(canvas.getContext('2d')), choreography, result, stage, layout);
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
    for (const title of ['Formation', 'Count', 'Seconds', 'Across', `From the front (${unit})`, 'Area']) {
      const cell = document.createElement('th');
      cell.textContent = title;
      head.append(cell);
    }
    const body = table.createTBody();
    formationsInOrder(choreography).forEach((formation) => {
      const t = formationTime(choreography, formation);
      const at = positionAt(result.frames, result.n, i, t, result.times);
      const { fromFront } = stagePlace(stage, at);
      const name = formation === 'start' ? 'Start' : formation === 'end' ? 'End' : `Formation ${formation + 1}`;
      const row = body.insertRow();
      for (const value of [name, countLabel(countAt(timing, t)), secondsAt(timing, t).toFixed(1), sideWords(stage, at), fromFront.toFixed(2), areaWords(stage, at)]) row.insertCell().textContent = value;
    });
    const alone = {
      ...choreography,
      start: [choreography.start[i]],
      end: [choreography.end[i]],
      dancers: [choreography.dancers[i]],
      pins: choreography.pins.filter((pin) => pin.dancer === i).map((pin) => ({ ...pin, dancer: 0 })),
      ...(choreography.formations ? { formations: choreography.formations.map((formation) => ({ ...formation, at: [formation.at[i]] })) } : {}),
    };
    const picture = stageSvg(alone, onlyDancer(result, i), stage, 1000);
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
    downloadBlob(new Blob([placesCsv(editor.choreography, got.result, got.floorStage)], { type: 'text/csv' }), `${baseNameFor(editor.choreography.title)}-places.csv`);
    editor.say('Saved every dancer’s place at every count as a CSV file.');
  });
  exportSvg.addEventListener('click', () => {
    const got = ready();
    if (!got) return;
    const text = svgText(stageSvg(editor.choreography, got.result, got.floorStage));
    downloadBlob(new Blob([text], { type: 'image/svg+xml' }), `${baseNameFor(editor.choreography.title)}.svg`);
    editor.say('Saved the picture of the piece as SVG: the stage, every path, mark and name, and a legend.');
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
    downloadBlob(png, `${baseNameFor(editor.choreography.title)}.png`);
    editor.say(`Saved the picture of the piece as PNG, ${PNG_WIDTH} pixels wide: the stage, every path, mark and name, and a legend.`);
  });
  exportCues.addEventListener('click', () => {
    const got = ready();
    if (!got) return;
    cueSheets(container, editor.choreography, got.result, got.floorStage);
    editor.say(`Cue sheets for ${editor.dancerCount} dancers: printing puts one on each page.`);
    window.print();
  });
}
