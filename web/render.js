// render.js: drawing the stage, the dancers and their trajectories on a canvas, sharp at any
// devicePixelRatio. Stage coordinates (the paper's pixels, y down) map to CSS pixels by a uniform
// scale that fits the stage in the canvas.
import { positionAt, sampleTimes } from './curves.js';
import { STAGE, dancerColor, dancerName } from './state.js';

const MARGIN = 24; // CSS pixels around the stage
const HANDLE_RADIUS = 7; // CSS pixels
const CURVE_STEPS_PER_FRAME = 4;
const DOTS_PER_TRAJECTORY = 5; // evenly spaced times, as the paper's figure 4 shows
const PIN_RADIUS = 7; // CSS pixels from a diamond's centre to its corners
const FORMATION_HALF_SIDE = 6; // CSS pixels: a key formation's places are squares

// The point of segment a-b closest to p, as [squared distance, fraction along the segment].
function closestOnSegment([px, py], [ax, ay], [bx, by]) {
  const [dx, dy] = [bx - ax, by - ay];
  const lengthSquared = dx * dx + dy * dy;
  const u = lengthSquared > 0 ? Math.min(Math.max(((px - ax) * dx + (py - ay) * dy) / lengthSquared, 0), 1) : 0;
  const [qx, qy] = [ax + dx * u - px, ay + dy * u - py];
  return [qx * qx + qy * qy, u];
}

export class StageView {
  constructor(canvas) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.scale = 1;
    this.offset = [0, 0];
  }

  // Matches the canvas's backing store to its CSS size times devicePixelRatio.
  resize() {
    const { width, height } = this.canvas.getBoundingClientRect();
    const ratio = window.devicePixelRatio || 1;
    this.canvas.width = Math.max(1, Math.round(width * ratio));
    this.canvas.height = Math.max(1, Math.round(height * ratio));
    this.ratio = ratio;
    this.cssSize = [width, height];
    this.scale = Math.max(Math.min((width - 2 * MARGIN) / STAGE.width, (height - 2 * MARGIN) / STAGE.height), 0.05);
    this.offset = [(width - STAGE.width * this.scale) / 2, (height - STAGE.height * this.scale) / 2];
  }

  // Stage point to CSS pixels relative to the canvas.
  toCanvas([x, y]) {
    return [this.offset[0] + x * this.scale, this.offset[1] + y * this.scale];
  }

  toStage([px, py]) {
    return [(px - this.offset[0]) / this.scale, (py - this.offset[1]) / this.scale];
  }

  get handleRadius() {
    return HANDLE_RADIUS;
  }

  get pinRadius() {
    return PIN_RADIUS;
  }

  // scene: {choreography, result (flat, or null), time (0..1, or null when not shown),
  //         selected (a dancer index or null), hovered (a hit: {kind: 'handle', dancer, which:
  //         'start' | 'end'}, {kind: 'trajectory', dancer, t, at}, ... or null), selectedPin (a pin
  //         index or null), formation (the index of the key formation being edited, or null)}
  draw({ choreography, result, time, selected, hovered, selectedPin = null, formation = null }) {
    const g = this.context;
    g.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    g.clearRect(0, 0, this.cssSize[0], this.cssSize[1]);
    this.drawStage();
    const n = choreography.start.length;
    const usable = result && result.n === n;
    const editing = formation !== null && choreography.formations?.[formation] ? choreography.formations[formation] : null;
    if (usable) {
      for (let k = 1; k <= DOTS_PER_TRAJECTORY; ++k) this.drawLinks(choreography, result, k / (DOTS_PER_TRAJECTORY + 1), '#c8c8c8', 1);
      this.sampleTrajectories(result);
      for (let i = 0; i < n; ++i) this.drawTrajectory(choreography, result, i);
    }
    (choreography.formations ?? []).forEach((keyFormation, k) => {
      if (k !== formation) this.drawFormation(choreography, keyFormation, false);
    });
    if (hovered?.kind === 'handle' && hovered.dancer < n) this.drawRadius(choreography, hovered);
    if (hovered?.kind === 'trajectory' && hovered.dancer < n) this.drawGrabPoint(choreography, hovered);
    g.globalAlpha = editing ? 0.4 : 1;
    for (let i = 0; i < n; ++i) this.drawHandles(choreography, i, i === selected);
    g.globalAlpha = 1;
    choreography.pins.forEach((pin, p) => {
      if (pin.dancer < n) this.drawPin(choreography, pin, p === selectedPin);
    });
    if (editing) {
      this.drawFormation(choreography, editing, true, selected);
    } else if (usable && time !== null) {
      this.drawLinks(choreography, result, time, '#777', 2);
      for (let i = 0; i < n; ++i) this.drawDancerAt(choreography, result, i, time);
    }
  }

  drawStage() {
    const g = this.context;
    const [x0, y0] = this.toCanvas([0, 0]);
    g.fillStyle = '#fbfaf7';
    g.strokeStyle = '#ddd8cc';
    g.lineWidth = 1;
    g.fillRect(x0, y0, STAGE.width * this.scale, STAGE.height * this.scale);
    g.strokeRect(x0, y0, STAGE.width * this.scale, STAGE.height * this.scale);
  }

  pointAt(result, i, time) {
    return this.toCanvas(positionAt(result.frames, result.n, i, time, result.times));
  }

  // Each trajectory sampled at the drawn times, in stage units, kept for hit-testing until the
  // next result.
  sampleTrajectories(result) {
    if (this.samples?.result === result) return;
    const frameCount = result.frames.length / (2 * result.n);
    const times = sampleTimes(frameCount, result.times, CURVE_STEPS_PER_FRAME);
    const points = Array.from({ length: result.n }, (_, i) => {
      const flat = new Float64Array(2 * times.length);
      times.forEach((time, s) => flat.set(positionAt(result.frames, result.n, i, time, result.times), 2 * s));
      return flat;
    });
    this.samples = { result, times, points };
  }

  // The point of a drawn trajectory nearest the canvas point, within reach (CSS pixels):
  // {dancer, t, at} with t strictly inside (0, 1) read off the drawn polyline, or null.
  nearestOnTrajectory(result, canvasPoint, reach) {
    if (!result) return null;
    this.sampleTrajectories(result);
    const { times, points } = this.samples;
    let best = null;
    let bestSquared = reach * reach;
    for (let i = points.length - 1; i >= 0; --i) {
      const flat = points[i];
      let previous = this.toCanvas([flat[0], flat[1]]);
      for (let s = 1; s < times.length; ++s) {
        const here = this.toCanvas([flat[2 * s], flat[2 * s + 1]]);
        const [squared, u] = closestOnSegment(canvasPoint, previous, here);
        if (squared < bestSquared) {
          bestSquared = squared;
          best = { dancer: i, t: times[s - 1] + (times[s] - times[s - 1]) * u };
        }
        previous = here;
      }
    }
    if (!best || !(best.t > 0 && best.t < 1)) return null;
    return { ...best, at: positionAt(result.frames, result.n, best.dancer, best.t, result.times) };
  }

  drawLinks(choreography, result, time, color, width) {
    const g = this.context;
    g.strokeStyle = color;
    g.lineWidth = width;
    g.beginPath();
    for (const [a, b] of choreography.links) {
      g.moveTo(...this.pointAt(result, a, time));
      g.lineTo(...this.pointAt(result, b, time));
    }
    g.stroke();
  }

  drawTrajectory(choreography, result, i) {
    const g = this.context;
    const flat = this.samples.points[i];
    g.strokeStyle = dancerColor(choreography, i);
    g.globalAlpha = 0.75;
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(...this.toCanvas([flat[0], flat[1]]));
    for (let s = 2; s < flat.length; s += 2) g.lineTo(...this.toCanvas([flat[s], flat[s + 1]]));
    g.stroke();
    g.globalAlpha = 1;
    g.fillStyle = '#222';
    for (let k = 1; k <= DOTS_PER_TRAJECTORY; ++k) {
      const [x, y] = this.pointAt(result, i, k / (DOTS_PER_TRAJECTORY + 1));
      g.beginPath();
      g.arc(x, y, 2.2, 0, 2 * Math.PI);
      g.fill();
    }
  }

  // The kernel radius r around the hovered position: the neighbours that influence this dancer.
  drawRadius(choreography, { dancer: i, which }) {
    const g = this.context;
    const [x, y] = this.toCanvas(choreography[which][i]);
    g.strokeStyle = dancerColor(choreography, i);
    g.globalAlpha = 0.45;
    g.setLineDash([6, 5]);
    g.lineWidth = 1;
    g.beginPath();
    g.arc(x, y, choreography.settings.radius * this.scale, 0, 2 * Math.PI);
    g.stroke();
    g.setLineDash([]);
    g.globalAlpha = 1;
  }

  // The start position as a hollow circle, the end position filled, as in the paper's figures.
  drawHandles(choreography, i, isSelected) {
    const g = this.context;
    const color = dancerColor(choreography, i);
    const [sx, sy] = this.toCanvas(choreography.start[i]);
    const [ex, ey] = this.toCanvas(choreography.end[i]);
    if (isSelected) {
      g.strokeStyle = '#111';
      g.lineWidth = 1;
      for (const [x, y] of [[sx, sy], [ex, ey]]) {
        g.beginPath();
        g.arc(x, y, HANDLE_RADIUS + 4, 0, 2 * Math.PI);
        g.stroke();
      }
    }
    g.lineWidth = 2.5;
    g.strokeStyle = color;
    g.fillStyle = '#fff';
    g.beginPath();
    g.arc(sx, sy, HANDLE_RADIUS, 0, 2 * Math.PI);
    g.fill();
    g.stroke();
    g.fillStyle = color;
    g.beginPath();
    g.arc(ex, ey, HANDLE_RADIUS, 0, 2 * Math.PI);
    g.fill();
    if (choreography.dancers[i]?.name) {
      g.fillStyle = '#333';
      g.font = '12px system-ui, sans-serif';
      g.fillText(dancerName(choreography, i), sx + HANDLE_RADIUS + 3, sy - HANDLE_RADIUS);
    }
  }

  // Where pressing would grab the hovered trajectory to pin it.
  drawGrabPoint(choreography, { dancer, at }) {
    const g = this.context;
    const [x, y] = this.toCanvas(at);
    g.strokeStyle = dancerColor(choreography, dancer);
    g.lineWidth = 2;
    g.beginPath();
    g.arc(x, y, 5, 0, 2 * Math.PI);
    g.stroke();
  }

  // A pin as a diamond at its place, in its dancer's colour.
  drawPin(choreography, pin, isSelected) {
    const g = this.context;
    const [x, y] = this.toCanvas(pin.at);
    const diamond = (r) => {
      g.beginPath();
      g.moveTo(x, y - r);
      g.lineTo(x + r, y);
      g.lineTo(x, y + r);
      g.lineTo(x - r, y);
      g.closePath();
    };
    if (isSelected) {
      g.strokeStyle = '#111';
      g.lineWidth = 1;
      diamond(PIN_RADIUS + 5);
      g.stroke();
    }
    g.fillStyle = dancerColor(choreography, pin.dancer);
    g.strokeStyle = '#111';
    g.lineWidth = 1.5;
    diamond(PIN_RADIUS);
    g.fill();
    g.stroke();
  }

  // A key formation's places as squares: strong (with its links) while it is being edited, faint
  // otherwise.
  drawFormation(choreography, formation, editing, selected = null) {
    const g = this.context;
    const points = formation.at.map((point) => this.toCanvas(point));
    if (editing) {
      g.strokeStyle = '#555';
      g.lineWidth = 2;
      g.beginPath();
      for (const [a, b] of choreography.links) {
        if (!points[a] || !points[b]) continue;
        g.moveTo(...points[a]);
        g.lineTo(...points[b]);
      }
      g.stroke();
    }
    const h = editing ? FORMATION_HALF_SIDE : FORMATION_HALF_SIDE - 2;
    g.globalAlpha = editing ? 1 : 0.35;
    points.forEach(([x, y], i) => {
      g.fillStyle = dancerColor(choreography, i);
      g.fillRect(x - h, y - h, 2 * h, 2 * h);
      if (editing) {
        g.strokeStyle = '#111';
        g.lineWidth = 1.5;
        g.strokeRect(x - h, y - h, 2 * h, 2 * h);
        if (i === selected) g.strokeRect(x - h - 4, y - h - 4, 2 * h + 8, 2 * h + 8);
      }
    });
    g.globalAlpha = 1;
  }

  drawDancerAt(choreography, result, i, time) {
    const g = this.context;
    const [x, y] = this.pointAt(result, i, time);
    g.fillStyle = dancerColor(choreography, i);
    g.strokeStyle = '#111';
    g.lineWidth = 1.5;
    g.beginPath();
    g.arc(x, y, HANDLE_RADIUS + 2, 0, 2 * Math.PI);
    g.fill();
    g.stroke();
  }
}

// The convergence plot of figure 6: steadiness error per pass, log scale.
export function drawConvergence(canvas, history) {
  const { width, height } = canvas.getBoundingClientRect();
  const ratio = window.devicePixelRatio || 1;
  canvas.width = Math.max(1, Math.round(width * ratio));
  canvas.height = Math.max(1, Math.round(height * ratio));
  const g = canvas.getContext('2d');
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, width, height);
  const values = Array.from(history ?? []).filter((value) => value > 0 && Number.isFinite(value));
  g.font = '11px system-ui, sans-serif';
  g.fillStyle = '#666';
  if (values.length === 0) {
    g.fillText('no passes run', 8, height / 2);
    return;
  }
  const logs = values.map(Math.log10);
  const low = Math.floor(Math.min(...logs));
  const high = Math.max(Math.ceil(Math.max(...logs)), low + 1);
  const left = 38;
  const bottom = height - 16;
  const x = (p) => left + ((width - left - 6) * p) / Math.max(values.length - 1, 1);
  const y = (log) => 6 + ((bottom - 6) * (high - log)) / (high - low);
  g.strokeStyle = '#e4e1d8';
  g.lineWidth = 1;
  for (let decade = low; decade <= high; ++decade) {
    g.beginPath();
    g.moveTo(left, y(decade));
    g.lineTo(width - 6, y(decade));
    g.stroke();
    g.fillText(`1e${decade}`, 2, y(decade) + 4);
  }
  g.fillText(`pass ${values.length}`, width - 60, height - 3);
  g.strokeStyle = '#d1495b';
  g.lineWidth = 1.5;
  g.beginPath();
  logs.forEach((log, p) => (p === 0 ? g.moveTo(x(p), y(log)) : g.lineTo(x(p), y(log))));
  g.stroke();
}
