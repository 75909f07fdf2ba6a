// render.js: drawing the stage, the dancers and their trajectories on a canvas, sharp at any
// devicePixelRatio. Stage coordinates (the paper's pixels, y down) map to CSS pixels by a uniform
// scale that fits the stage in the canvas.
import { positionAt } from './curves.js';
import { STAGE, dancerColor, dancerName } from './state.js';

const MARGIN = 24; // CSS pixels around the stage
const HANDLE_RADIUS = 7; // CSS pixels
const CURVE_STEPS_PER_FRAME = 4;
const DOTS_PER_TRAJECTORY = 5; // evenly spaced times, as the paper's figure 4 shows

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

  // scene: {choreography, result (flat, or null), time (0..1, or null when not shown),
  //         selected (a dancer index or null), hovered ({dancer, which: 'start' | 'end'} or null)}
  draw({ choreography, result, time, selected, hovered }) {
    const g = this.context;
    g.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    g.clearRect(0, 0, this.cssSize[0], this.cssSize[1]);
    this.drawStage();
    const n = choreography.start.length;
    const usable = result && result.n === n;
    if (usable) {
      for (let k = 1; k <= DOTS_PER_TRAJECTORY; ++k) this.drawLinks(choreography, result, k / (DOTS_PER_TRAJECTORY + 1), '#c8c8c8', 1);
      for (let i = 0; i < n; ++i) this.drawTrajectory(choreography, result, i);
    }
    if (hovered && hovered.dancer < n) this.drawRadius(choreography, hovered);
    for (let i = 0; i < n; ++i) this.drawHandles(choreography, i, i === selected);
    if (usable && time !== null) {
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
    return this.toCanvas(positionAt(result.frames, result.n, i, time));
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
    const frameCount = result.frames.length / (2 * result.n);
    const steps = (frameCount - 1) * CURVE_STEPS_PER_FRAME;
    g.strokeStyle = dancerColor(choreography, i);
    g.globalAlpha = 0.75;
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(...this.pointAt(result, i, 0));
    for (let s = 1; s <= steps; ++s) g.lineTo(...this.pointAt(result, i, s / steps));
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
