// SPDX-License-Identifier: MIT
// stage-units.js: the real stage under the piece (the file's `stage`,
// src/core/model/choreography.h): its floor drawn under everything (a grid of metres or of 5 feet,
// the centre line, the audience's side; on a football field the yard lines, their numbers, the
// hashes and the marchers' steps), the presets a piece is put on, and snapping of dragged places to
// that grid. File coordinates stay as they are: a stage of `width` x `depth` units (m or ft) has
// its corner of least x and y at `corner`, `scale` file units to the unit. A piece without a stage
// is shown on the one the core fits to it (src/core/model/stage.h), asked for once when the piece
// is opened.
import { setText } from '../panels/page-writes.js';
import { rules } from '../solver/rules.js';
import { SambaError } from '../solver/samba.js';
import { CanvasPen } from '../stage/pen.js';
import { placesBox } from '../stage/view.js';

// The limits drone-show tools check a show against: 3 m apart, 10 m/s, 4 m/s². The other presets
// keep a performer's (the core's defaults, or the piece's own).
export const DRONE_LIMITS = Object.freeze({ spacing: 3, speed: 10, acceleration: 4 });

export const PRESETS = Object.freeze([
  { id: 'dance', label: 'Dance stage, 12 × 8 m', stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, hashes: 'college' } },
  { id: 'field', label: 'Football field, college hashes', stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, hashes: 'college' } },
  { id: 'field-high-school', label: 'Football field, high-school hashes', stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, hashes: 'high-school' } },
  { id: 'field-pro', label: 'Football field, pro hashes', stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5, hashes: 'pro' } },
  { id: 'drones', label: 'Free area for drones, 100 × 100 m', stage: { width: 100, depth: 100, unit: 'm', audience: 'none', scale: 8, hashes: 'college' }, limits: DRONE_LIMITS },
]);

const FLOOR = '#fbfaf7';
const EDGE = '#b9b1a0';
const GRID = '#ebe6db';
const MAJOR = '#d6cfbf';
const CENTRE = '#9a8f78';
const MIN_GRID_PIXELS = 6; // finer grids than this are left out
const FIELD_YARD = 3; // feet
const END_ZONE = 30; // feet
// Hash marks from each sideline, in feet: college 60 ft, high school 53 ft 4 in (the field in
// thirds), the professional league 70 ft 9 in.
export const HASHES_FROM_SIDELINE = Object.freeze({ college: 60, 'high-school': 53 + 1 / 3, pro: 70.75 });
// A marcher's step at 8 to 5 (8 steps to the 5 yards between yard lines): 22.5 inches. Counted from
// the corner, the steps fall on the goal lines, the yard lines and the hashes.
export const MARCH_STEP = (5 * FIELD_YARD) / 8; // feet

export const isField = (stage) => stage.unit === 'ft' && stage.width === 360 && stage.depth === 160;

// The grid's steps in stage units, finer first: half metres and metres, feet and 5 feet, or on a
// football field the marcher's steps and the 5 yards between yard lines.
export function gridSteps(stage) {
  if (isField(stage)) return [MARCH_STEP, 5 * FIELD_YARD];
  return stage.unit === 'ft' ? [1, 5] : [0.5, 1];
}

// The step of the finest grid drawn at a view's scale (file units to the CSS pixel): finer grids are
// left out, and the coarsest is used when none is drawn.
function drawnStep(stage, viewScale) {
  const steps = gridSteps(stage);
  return steps.find((step) => step * stage.scale * viewScale >= MIN_GRID_PIXELS) ?? steps.at(-1);
}

// The grid point nearest a place (file units), on the finest grid drawn at the view's scale.
export function snapToGrid(stage, viewScale, [x, y]) {
  const step = drawnStep(stage, viewScale) * stage.scale;
  const [cx, cy] = stage.corner;
  return [cx + Math.round((x - cx) / step) * step, cy + Math.round((y - cy) / step) * step];
}

export function stageBox({ width, depth, scale, corner }) {
  return { left: corner[0], top: corner[1], right: corner[0] + width * scale, bottom: corner[1] + depth * scale };
}

export function describeStage({ width, depth, unit, audience }) {
  const side = audience === 'none' ? 'no audience side' : `audience at the ${audience}`;
  return `${width} × ${depth} ${unit}, ${side}`;
}

// The preset a stage is (its size, unit, scale, audience and hashes), or undefined.
export const presetOf = (stage) =>
  PRESETS.find(({ stage: preset }) => ['width', 'depth', 'unit', 'audience', 'scale'].every((key) => preset[key] === stage[key]) && (!isField(stage) || preset.hashes === (stage.hashes ?? 'college')));

// The centre line (front to back through the middle of the stage) as the point it passes through
// and the axis it is across: x (0) for an audience at the bottom, the top or none, y (1) for one at
// the left or the right.
export function centreLine(stage) {
  const box = stageBox(stage);
  return { centre: [(box.left + box.right) / 2, (box.top + box.bottom) / 2], axis: stage.audience === 'left' || stage.audience === 'right' ? 1 : 0 };
}

// The limits a piece takes on a preset: the drones' on the drone area; on a stage or a field the
// piece's own, or a performer's (the core's defaults) where the piece had the drones'.
export function limitsOnPreset(limits, preset) {
  if (preset.limits) return { ...preset.limits };
  const droneLimits = Object.entries(DRONE_LIMITS).every(([field, value]) => limits[field] === value);
  return droneLimits ? { ...rules().defaultLimits } : limits;
}

// The piece put on a preset's stage: every place (start, end, key formations, pins) scaled about
// the places' centre and moved to the stage's centre, keeping its shape. Its size in metres is
// kept where it fits (the solver's radius scaled with it, so that the same piece moves the same
// way); a piece too large for the stage is scaled down until its places, with a quarter of the
// spacing limit of room beyond the outer ones, fit. Returns {choreography, scaled}: scaled the factor of its size in
// metres (1 when kept).
export function fittedToStage(choreography, from, preset, spacingLimit) {
  const box = placesBox(choreography);
  const metres = (stage) => stage.scale / (stage.unit === 'ft' ? 0.3048 : 1); // file units a metre
  const kept = metres(preset.stage) / metres(from);
  const room = [preset.stage.width * preset.stage.scale, preset.stage.depth * preset.stage.scale];
  const margin = (spacingLimit / 2) * metres(preset.stage);
  const extent = [box.right - box.left, box.bottom - box.top];
  const fits = Math.min(...extent.map((size, axis) => (size > 0 ? Math.max(room[axis] - margin, 0) / size : Infinity)));
  const factor = Math.min(kept, fits);
  const centre = [(box.left + box.right) / 2, (box.top + box.bottom) / 2];
  const stage = { ...preset.stage, corner: [0, 0] };
  const middle = [(stage.width * stage.scale) / 2, (stage.depth * stage.scale) / 2];
  const place = ([x, y]) => [middle[0] + (x - centre[0]) * factor, middle[1] + (y - centre[1]) * factor];
  const radius = Math.min(Math.max(choreography.settings.radius * factor, rules().limits.minRadius), rules().limits.maxRadius);
  return {
    choreography: {
      ...choreography,
      start: choreography.start.map(place),
      end: choreography.end.map(place),
      pins: choreography.pins.map((pin) => ({ ...pin, at: place(pin.at) })),
      ...(choreography.formations ? { formations: choreography.formations.map((formation) => ({ ...formation, at: formation.at.map(place) })) } : {}),
      settings: { ...choreography.settings, radius },
      stage,
    },
    scaled: factor / kept,
  };
}

// Lines across the box every `step` stage units from the corner, when they are far enough apart.
function gridLines(pen, view, stage, step, color) {
  if (step * stage.scale * view.scale < MIN_GRID_PIXELS) return;
  const box = stageBox(stage);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  const lines = [];
  for (let u = step; u < stage.width - 1e-9; u += step) {
    const [x] = view.toCanvas([box.left + u * stage.scale, 0]);
    lines.push([x, y0, x, y1]);
  }
  for (let v = step; v < stage.depth - 1e-9; v += step) {
    const [, y] = view.toCanvas([0, box.top + v * stage.scale]);
    lines.push([x0, y, x1, y]);
  }
  pen.segments(lines, { stroke: color, width: view.lineScale ?? 1 }, 'grid');
}

function drawAudience(pen, view, stage) {
  if (stage.audience === 'none') return;
  const box = stageBox(stage);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  const edges = { bottom: [x0, y1, x1, y1], top: [x0, y0, x1, y0], left: [x0, y0, x0, y1], right: [x1, y0, x1, y1] };
  const [ax, ay, bx, by] = edges[stage.audience];
  const k = view.textScale ?? 1;
  pen.segments([[ax, ay, bx, by]], { stroke: CENTRE, width: 4 * k }, 'audience');
  const text = { size: 12 * k, fill: CENTRE, anchor: 'middle' };
  const label = 'Audience';
  if (stage.audience === 'bottom') pen.text((ax + bx) / 2, ay + 6 * k, label, { ...text, baseline: 'top' }, 'audience');
  else if (stage.audience === 'top') pen.text((ax + bx) / 2, ay - 6 * k, label, { ...text, baseline: 'bottom' }, 'audience');
  else pen.text(ax + (stage.audience === 'left' ? -8 : 8) * k, (ay + by) / 2, label, { ...text, baseline: 'middle', rotate: stage.audience === 'left' ? -Math.PI / 2 : Math.PI / 2 }, 'audience');
}

// Yard lines every 5 yards between the goal lines, numbers every 10, hashes at every yard.
function drawField(pen, view, stage) {
  const box = stageBox(stage);
  const toX = (feet) => view.toCanvas([box.left + feet * stage.scale, 0])[0];
  const toY = (feet) => view.toCanvas([0, box.top + feet * stage.scale])[1];
  const k = view.textScale ?? 1;
  const yardLines = [];
  for (let feet = END_ZONE; feet <= stage.width - END_ZONE + 1e-9; feet += 5 * FIELD_YARD) yardLines.push([toX(feet), toY(0), toX(feet), toY(stage.depth)]);
  pen.segments(yardLines, { stroke: MAJOR, width: view.lineScale ?? 1 }, 'yard-lines');
  const hashes = [];
  const fromSideline = HASHES_FROM_SIDELINE[stage.hashes] ?? HASHES_FROM_SIDELINE.college;
  for (const hash of [fromSideline, stage.depth - fromSideline]) {
    if (hash <= 0 || hash >= stage.depth) continue;
    for (let feet = END_ZONE; feet <= stage.width - END_ZONE + 1e-9; feet += FIELD_YARD) hashes.push([toX(feet), toY(hash) - 3 * k, toX(feet), toY(hash) + 3 * k]);
  }
  pen.segments(hashes, { stroke: CENTRE, width: view.lineScale ?? 1 }, 'hashes');
  const middle = stage.width / 2;
  for (let feet = END_ZONE + 10 * FIELD_YARD; feet < stage.width - END_ZONE - 1e-9; feet += 10 * FIELD_YARD) {
    const yards = Math.round((middle - Math.abs(feet - middle)) / FIELD_YARD) - END_ZONE / FIELD_YARD;
    pen.text(toX(feet), toY(stage.depth) - 4 * k, String(yards), { size: 11 * k, fill: CENTRE, anchor: 'middle', baseline: 'bottom' }, 'yard-number');
  }
}

// The floor through a pen (pen.js) and a view ({toCanvas, scale}; a picture's also gives
// textScale and lineScale, its sizes of text and lines against the stage's CSS pixels).
export function paintFloor(pen, view, stage) {
  const box = stageBox(stage);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  const line = view.lineScale ?? 1;
  pen.rect(x0, y0, x1 - x0, y1 - y0, { fill: FLOOR }, 'floor');
  const [fine, coarse] = gridSteps(stage);
  gridLines(pen, view, stage, fine, GRID);
  if (isField(stage)) drawField(pen, view, stage);
  else gridLines(pen, view, stage, coarse, MAJOR);
  // The centre line, front to back.
  const { centre, axis } = centreLine(stage);
  const [cx, cy] = view.toCanvas(centre);
  pen.segments([axis === 0 ? [cx, y0, cx, y1] : [x0, cy, x1, cy]], { stroke: CENTRE, width: line, dash: [6 * line, 4 * line] }, 'centre-line');
  pen.rect(x0, y0, x1 - x0, y1 - y0, { stroke: EDGE, width: line }, 'stage-edge');
  drawAudience(pen, view, stage);
}

export const paintStage = (g, view, stage) => paintFloor(new CanvasPen(g), view, stage);

export function attachStageUnits(elements, editor, stage, validator) {
  const { stagePreset, stageSize, snapGrid } = elements;
  let fitted = null; // the core's stage for the piece opened, when it has none of its own

  function fittedStage() {
    try {
      return validator.validate(JSON.stringify(editor.choreography)).choreography.stage;
    } catch (error) {
      if (error instanceof SambaError) return null;
      throw error;
    }
  }
  // A piece without a stage of its own shows the one fitted when it was opened, or, come back to by
  // Undo after one with a stage, the one fitted to it then.
  const current = () => editor.choreography.stage ?? (fitted ??= fittedStage());

  // The menu names the stage in use: a preset, or this piece's own.
  const own = new Option('', '');
  stagePreset.replaceChildren(own, ...PRESETS.map((preset) => new Option(preset.label, preset.id)));

  function show() {
    const floor = current();
    setText(stageSize, floor ? describeStage(floor) : '');
    const preset = floor ? presetOf(floor) : undefined;
    own.hidden = preset !== undefined;
    own.textContent = floor ? `This piece’s stage, ${floor.width} × ${floor.depth} ${floor.unit}` : 'This piece’s stage';
    if (document.activeElement !== stagePreset || stagePreset.value === (preset?.id ?? '')) stagePreset.value = preset?.id ?? '';
    stage.renderer.floor = floor;
    stage.requestDraw();
  }
  stage.renderer.paintFloor = (g, view) => {
    if (current()) paintStage(g, view, current());
  };
  stage.floorBox = () => (current() ? stageBox(current()) : null);

  editor.listen((changes) => {
    if (changes.opened) {
      fitted = editor.choreography.stage ? null : fittedStage();
      // The stage fitted the view before this piece's stage was known.
      stage.fit();
    }
    if (changes.choreography) show();
  });
  fitted = editor.choreography.stage ? null : fittedStage();
  editor.floor = current;
  show();

  stagePreset.addEventListener('change', () => {
    const preset = PRESETS.find((entry) => entry.id === stagePreset.value);
    if (!preset || !current()) return show();
    const before = editor.limits;
    const limits = limitsOnPreset(before, preset);
    const { choreography, scaled } = fittedToStage(editor.choreography, current(), preset, limits.spacing);
    const changed = Object.keys(limits).some((field) => limits[field] !== before[field]);
    editor.commit(changed ? { ...choreography, limits } : choreography, `put the piece on the ${preset.label.toLowerCase()}`);
    const size = scaled === 1 ? 'at its size' : `scaled to ${Math.round(scaled * 100)}% of its size to fit`;
    const checked = changed ? ` Checked against ${limits.spacing} m apart, ${limits.speed} m/s and ${limits.acceleration} m/s².` : '';
    editor.say(`The piece is on the ${preset.label.toLowerCase()}, ${size} and centred.${checked} Undo puts it back.`);
    stage.fit();
  });
  // While on, a place dragged on the stage lands on the nearest point of the grid drawn (stage-input.js).
  const snap = (place) => (current() ? snapToGrid(current(), stage.view.scale, place) : place);
  snapGrid.addEventListener('change', () => {
    stage.snapPlace = snapGrid.checked ? snap : null;
  });
  return { current };
}
