// SPDX-License-Identifier: MIT
// stage-words.js: places in the words performers use. Stage left and right are the performer's, who
// faces the audience (with the audience at the bottom as drawn, stage left is to the right of the
// picture); upstage is away from the audience, downstage towards it. The stage is cut in thirds each
// way into the nine areas of a stage ("downstage left", "centre stage", "upstage right"). Where there
// is no audience side (drones), left and right are the picture's and no area is named. Pure.
import { stageBox } from './stage-units.js';

// Which way stage left, and downstage, lie as drawn (y down), for each audience side.
const FACING = {
  bottom: { left: [1, 0], down: [0, 1] },
  top: { left: [-1, 0], down: [0, -1] },
  left: { left: [0, 1], down: [-1, 0] },
  right: { left: [0, -1], down: [1, 0] },
  none: { left: [1, 0], down: [0, 1] },
};

const round = (x) => Number(x.toFixed(2));

// A place (file units) in stage units from the centre of the stage: `left` towards stage left (the
// picture's right where there is no audience), `down` towards the audience; and as fractions of
// the half width and half depth.
export function performerPlace(stage, [x, y]) {
  const box = stageBox(stage);
  const dx = (x - (box.left + box.right) / 2) / stage.scale;
  const dy = (y - (box.top + box.bottom) / 2) / stage.scale;
  const { left, down } = FACING[stage.audience] ?? FACING.none;
  const across = left[0] !== 0 ? stage.width : stage.depth; // the stage's extent across the audience's view
  const deep = down[0] !== 0 ? stage.width : stage.depth;
  const toLeft = left[0] * dx + left[1] * dy;
  const toFront = down[0] * dx + down[1] * dy;
  return { left: toLeft, down: toFront, leftFraction: toLeft / (across / 2), downFraction: toFront / (deep / 2) };
}

// "1.5 m stage left", "0.75 m stage right", "on the centre line"; with no audience "1.5 m right of
// centre" (as drawn).
export function sideWords(stage, point) {
  const { left } = performerPlace(stage, point);
  const distance = round(Math.abs(left));
  if (distance === 0) return 'on the centre line';
  if (stage.audience === 'none') return `${distance} ${stage.unit} ${left > 0 ? 'right' : 'left'} of centre`;
  return `${distance} ${stage.unit} stage ${left > 0 ? 'left' : 'right'}`;
}

// The area of the stage a place is in: "downstage left", "stage right", "centre stage", "upstage
// centre"; "" where there is no audience; "off the stage" beyond its edges.
export function areaWords(stage, point) {
  if (stage.audience === 'none') return '';
  const { leftFraction, downFraction } = performerPlace(stage, point);
  if (Math.abs(leftFraction) > 1 + 1e-9 || Math.abs(downFraction) > 1 + 1e-9) return 'off the stage';
  const column = leftFraction > 1 / 3 ? 'left' : leftFraction < -1 / 3 ? 'right' : 'centre';
  const row = downFraction > 1 / 3 ? 'downstage' : downFraction < -1 / 3 ? 'upstage' : '';
  if (!row) return column === 'centre' ? 'centre stage' : `stage ${column}`;
  return `${row} ${column}`;
}

// The edge of the stage (as drawn: left, right, top, bottom) a dancer is past, in words: "past stage
// left", "downstage, past the front edge", "upstage, past the back edge"; with no audience, "past
// the left edge" as drawn.
export function edgeWords(stage, edge) {
  const drawn = { left: [-1, 0], right: [1, 0], top: [0, -1], bottom: [0, 1] }[edge];
  if (stage.audience === 'none') return `past the ${edge} edge`;
  const { left, down } = FACING[stage.audience];
  if (drawn[0] * left[0] + drawn[1] * left[1] === 1) return 'past stage left';
  if (drawn[0] * left[0] + drawn[1] * left[1] === -1) return 'past stage right';
  if (drawn[0] * down[0] + drawn[1] * down[1] === 1) return 'downstage, past the front edge';
  return 'upstage, past the back edge';
}
