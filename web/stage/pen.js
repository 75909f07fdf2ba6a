// SPDX-License-Identifier: MIT
// pen.js: the few shapes the stage's floor and the exported pictures are drawn with, onto a canvas
// (CanvasPen, for the stage and the PNG picture) or into an SVG element (SvgPen, for the SVG
// picture: plain elements with their style as attributes, which a vector editor opens and edits).
// Coordinates are the output's own (canvas or SVG user units). Styles: {fill, stroke, width, dash
// ([on, off]), opacity}; text: {size, weight, fill, anchor ('start', 'middle', 'end'), baseline
// ('middle', 'top', 'bottom', 'alphabetic'), rotate (radians about the anchor point)}. A `kind`
// names what a shape is (an SVG class: "start", "end", "path", "label"...); the canvas ignores it.
export const FONT_FAMILY = 'system-ui, sans-serif';

const SVG_NS = 'http://www.w3.org/2000/svg';

export class CanvasPen {
  constructor(context) {
    this.g = context;
  }

  // A canvas has no groups: what is drawn inside is drawn as it is.
  group(_kind, draw) {
    draw();
  }

  paint({ fill, stroke, width = 1, dash = null, opacity = 1 }) {
    const { g } = this;
    g.globalAlpha = opacity;
    if (fill) {
      g.fillStyle = fill;
      g.fill();
    }
    if (stroke) {
      g.strokeStyle = stroke;
      g.lineWidth = width;
      g.setLineDash(dash ?? []);
      g.stroke();
      g.setLineDash([]);
    }
    g.globalAlpha = 1;
  }

  // Separate straight segments [[x0, y0, x1, y1], ...], one stroke.
  segments(list, style) {
    const { g } = this;
    g.beginPath();
    for (const [x0, y0, x1, y1] of list) {
      g.moveTo(x0, y0);
      g.lineTo(x1, y1);
    }
    this.paint(style);
  }

  polyline(points, style) {
    const { g } = this;
    g.beginPath();
    points.forEach(([x, y], k) => (k === 0 ? g.moveTo(x, y) : g.lineTo(x, y)));
    this.paint(style);
  }

  polygon(points, style) {
    const { g } = this;
    g.beginPath();
    points.forEach(([x, y], k) => (k === 0 ? g.moveTo(x, y) : g.lineTo(x, y)));
    g.closePath();
    this.paint(style);
  }

  circle(x, y, r, style) {
    this.g.beginPath();
    this.g.arc(x, y, r, 0, 2 * Math.PI);
    this.paint(style);
  }

  rect(x, y, width, height, style) {
    this.g.beginPath();
    this.g.rect(x, y, width, height);
    this.paint(style);
  }

  text(x, y, text, { size, weight = 'normal', fill, anchor = 'start', baseline = 'alphabetic', rotate = 0 }) {
    const { g } = this;
    g.save();
    g.translate(x, y);
    if (rotate) g.rotate(rotate);
    g.font = `${weight} ${size}px ${FONT_FAMILY}`;
    g.fillStyle = fill;
    g.textAlign = anchor === 'middle' ? 'center' : anchor;
    g.textBaseline = baseline;
    g.fillText(text, 0, 0);
    g.restore();
  }
}

const BASELINES = { middle: 'central', top: 'hanging', bottom: 'text-after-edge', alphabetic: 'alphabetic' };
const number = (x) => String(Number(x.toFixed(2)));

export class SvgPen {
  constructor(svg) {
    this.svg = svg;
    this.parent = svg;
  }

  element(name, attributes, kind) {
    const element = document.createElementNS(SVG_NS, name);
    if (kind) element.setAttribute('class', kind);
    for (const [key, value] of Object.entries(attributes)) if (value !== undefined && value !== null) element.setAttribute(key, typeof value === 'number' ? number(value) : value);
    this.parent.append(element);
    return element;
  }

  style({ fill, stroke, width = 1, dash = null, opacity = 1 }) {
    return {
      fill: fill ?? 'none',
      stroke: stroke ?? undefined,
      'stroke-width': stroke ? width : undefined,
      'stroke-dasharray': dash ? dash.map(number).join(' ') : undefined,
      opacity: opacity === 1 ? undefined : opacity,
    };
  }

  // Shapes drawn inside the callback go into a group of their own (an SVG <g> of class `kind`).
  group(kind, draw) {
    const outer = this.parent;
    this.parent = this.element('g', {}, kind);
    draw();
    this.parent = outer;
  }

  segments(list, style, kind) {
    if (list.length === 0) return;
    const d = list.map(([x0, y0, x1, y1]) => `M${number(x0)} ${number(y0)}L${number(x1)} ${number(y1)}`).join('');
    this.element('path', { d, ...this.style(style) }, kind);
  }

  polyline(points, style, kind) {
    this.element('polyline', { points: points.map(([x, y]) => `${number(x)},${number(y)}`).join(' '), ...this.style(style) }, kind);
  }

  polygon(points, style, kind) {
    this.element('polygon', { points: points.map(([x, y]) => `${number(x)},${number(y)}`).join(' '), ...this.style(style) }, kind);
  }

  circle(x, y, r, style, kind) {
    this.element('circle', { cx: x, cy: y, r, ...this.style(style) }, kind);
  }

  rect(x, y, width, height, style, kind) {
    this.element('rect', { x, y, width, height, ...this.style(style) }, kind);
  }

  text(x, y, text, { size, weight = 'normal', fill, anchor = 'start', baseline = 'alphabetic', rotate = 0 }, kind) {
    const element = this.element(
      'text',
      {
        x,
        y,
        'font-family': FONT_FAMILY,
        'font-size': size,
        'font-weight': weight === 'normal' ? undefined : weight,
        fill,
        'text-anchor': anchor,
        'dominant-baseline': BASELINES[baseline],
        transform: rotate ? `rotate(${number((rotate * 180) / Math.PI)} ${number(x)} ${number(y)})` : undefined,
      },
      kind,
    );
    element.textContent = text;
    return element;
  }
}
