// stage-units.js: the real stage under the piece (the file's `stage`, src/core/choreography.h): its
// floor drawn under everything (a grid of metres or of 5 feet, the centre line, the audience's side;
// on a football field the yard lines, their numbers, the hashes and the marchers' steps), the presets a
// piece is put on, and snapping of dragged places to that grid. File coordinates stay as they are: a stage of `width` x `depth` units (m or ft) has its corner
// of least x and y at `corner`, `scale` file units to the unit. A piece without a stage is shown on
// the one the core fits to it (src/core/stage.h), asked for once when the piece is opened.
import { setText } from './page-writes.js';
import { SambaError } from './samba.js';
import { placesBox } from './view.js';

export const PRESETS = Object.freeze([
  { id: 'dance', label: 'Dance stage, 12 × 8 m', stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50 } },
  { id: 'field', label: 'Football field, 360 × 160 ft', stage: { width: 360, depth: 160, unit: 'ft', audience: 'bottom', scale: 2.5 } },
  { id: 'drones', label: 'Free area for drones, 100 × 100 m', stage: { width: 100, depth: 100, unit: 'm', audience: 'none', scale: 8 } },
]);

const FLOOR = '#fbfaf7';
const EDGE = '#b9b1a0';
const GRID = '#ebe6db';
const MAJOR = '#d6cfbf';
const CENTRE = '#9a8f78';
const MIN_GRID_PIXELS = 6; // finer grids than this are left out
const FIELD_YARD = 3; // feet
const END_ZONE = 30; // feet
const HASH_FROM_SIDELINE = 60; // feet (college hashes)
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

// A preset's stage centred on the piece's places.
export function placedStage(choreography, preset) {
  const box = placesBox(choreography);
  const centre = [(box.left + box.right) / 2, (box.top + box.bottom) / 2];
  const { width, depth, scale } = preset.stage;
  return { ...preset.stage, corner: [centre[0] - (width * scale) / 2, centre[1] - (depth * scale) / 2] };
}

// Lines across the box every `step` stage units from the corner, when they are far enough apart.
function gridLines(g, view, stage, step, color) {
  if (step * stage.scale * view.scale < MIN_GRID_PIXELS) return;
  const box = stageBox(stage);
  g.strokeStyle = color;
  g.beginPath();
  for (let u = step; u < stage.width - 1e-9; u += step) {
    const [x] = view.toCanvas([box.left + u * stage.scale, 0]);
    g.moveTo(x, view.toCanvas([0, box.top])[1]);
    g.lineTo(x, view.toCanvas([0, box.bottom])[1]);
  }
  for (let v = step; v < stage.depth - 1e-9; v += step) {
    const [, y] = view.toCanvas([0, box.top + v * stage.scale]);
    g.moveTo(view.toCanvas([box.left, 0])[0], y);
    g.lineTo(view.toCanvas([box.right, 0])[0], y);
  }
  g.stroke();
}

function drawAudience(g, view, stage) {
  if (stage.audience === 'none') return;
  const box = stageBox(stage);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  const edges = { bottom: [x0, y1, x1, y1], top: [x0, y0, x1, y0], left: [x0, y0, x0, y1], right: [x1, y0, x1, y1] };
  const [ax, ay, bx, by] = edges[stage.audience];
  g.strokeStyle = CENTRE;
  g.lineWidth = 4;
  g.beginPath();
  g.moveTo(ax, ay);
  g.lineTo(bx, by);
  g.stroke();
  g.lineWidth = 1;
  g.fillStyle = CENTRE;
  g.font = '12px system-ui, sans-serif';
  g.textAlign = 'center';
  g.textBaseline = stage.audience === 'top' ? 'bottom' : 'top';
  const label = 'Audience';
  if (stage.audience === 'bottom') g.fillText(label, (ax + bx) / 2, ay + 6);
  else if (stage.audience === 'top') g.fillText(label, (ax + bx) / 2, ay - 6);
  else {
    g.save();
    g.translate(ax + (stage.audience === 'left' ? -8 : 8), (ay + by) / 2);
    g.rotate(stage.audience === 'left' ? -Math.PI / 2 : Math.PI / 2);
    g.textBaseline = 'middle';
    g.fillText(label, 0, 0);
    g.restore();
  }
}

// Yard lines every 5 yards between the goal lines, numbers every 10, hashes at every yard.
function drawField(g, view, stage) {
  const box = stageBox(stage);
  const toX = (feet) => view.toCanvas([box.left + feet * stage.scale, 0])[0];
  const toY = (feet) => view.toCanvas([0, box.top + feet * stage.scale])[1];
  g.strokeStyle = MAJOR;
  g.beginPath();
  for (let feet = END_ZONE; feet <= stage.width - END_ZONE + 1e-9; feet += 5 * FIELD_YARD) {
    g.moveTo(toX(feet), toY(0));
    g.lineTo(toX(feet), toY(stage.depth));
  }
  g.stroke();
  g.strokeStyle = CENTRE;
  g.beginPath();
  for (const hash of [HASH_FROM_SIDELINE, stage.depth - HASH_FROM_SIDELINE]) {
    if (hash <= 0 || hash >= stage.depth) continue;
    for (let feet = END_ZONE; feet <= stage.width - END_ZONE + 1e-9; feet += FIELD_YARD) {
      g.moveTo(toX(feet), toY(hash) - 3);
      g.lineTo(toX(feet), toY(hash) + 3);
    }
  }
  g.stroke();
  g.fillStyle = CENTRE;
  g.font = '11px system-ui, sans-serif';
  g.textAlign = 'center';
  g.textBaseline = 'bottom';
  const middle = stage.width / 2;
  for (let feet = END_ZONE + 10 * FIELD_YARD; feet < stage.width - END_ZONE - 1e-9; feet += 10 * FIELD_YARD) {
    const yards = Math.round((middle - Math.abs(feet - middle)) / FIELD_YARD) - END_ZONE / FIELD_YARD;
    g.fillText(String(yards), toX(feet), toY(stage.depth) - 4);
  }
}

export function paintStage(g, view, stage) {
  const box = stageBox(stage);
  const [x0, y0] = view.toCanvas([box.left, box.top]);
  const [x1, y1] = view.toCanvas([box.right, box.bottom]);
  g.fillStyle = FLOOR;
  g.fillRect(x0, y0, x1 - x0, y1 - y0);
  g.lineWidth = 1;
  const [fine, coarse] = gridSteps(stage);
  gridLines(g, view, stage, fine, GRID);
  if (isField(stage)) drawField(g, view, stage);
  else gridLines(g, view, stage, coarse, MAJOR);
  // The centre line, front to back.
  const [cx] = view.toCanvas([(box.left + box.right) / 2, 0]);
  g.strokeStyle = CENTRE;
  g.setLineDash([6, 4]);
  g.beginPath();
  g.moveTo(cx, y0);
  g.lineTo(cx, y1);
  g.stroke();
  g.setLineDash([]);
  g.strokeStyle = EDGE;
  g.strokeRect(x0, y0, x1 - x0, y1 - y0);
  drawAudience(g, view, stage);
}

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
  const current = () => editor.choreography.stage ?? fitted;

  stagePreset.replaceChildren(
    new Option('Stage…', ''),
    ...PRESETS.map((preset) => new Option(preset.label, preset.id)),
  );

  function show() {
    const floor = current();
    setText(stageSize, floor ? describeStage(floor) : '');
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
  show();

  stagePreset.addEventListener('change', () => {
    const preset = PRESETS.find((entry) => entry.id === stagePreset.value);
    stagePreset.value = '';
    if (!preset) return;
    editor.commit({ ...editor.choreography, stage: placedStage(editor.choreography, preset) });
    editor.say(`The piece is on a ${preset.label.toLowerCase()}; the dancers stay where they are.`);
    stage.fit();
  });
  // While on, a place dragged on the stage lands on the nearest point of the grid drawn (stage-input.js).
  const snap = (place) => (current() ? snapToGrid(current(), stage.view.scale, place) : place);
  snapGrid.addEventListener('change', () => {
    stage.snapPlace = snapGrid.checked ? snap : null;
  });
  return { current };
}
