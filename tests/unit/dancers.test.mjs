// SPDX-License-Identifier: MIT
// dancers.js: a palette that tells 24 dancers apart with and without red-green colour blindness,
// labels that can be read on their marks, initials, and the rules for names.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { PALETTE, dancerLabel, sectionColor } from '../../web/piece/dancers.js';
import { textColorOn } from '../../web/stage/render.js';
import { nameProblem } from '../../web/solver/rules.js';
import { withDefaults } from '../../web/piece/state.js';
import { contrast, deltaE2000, hexToRgb, labOfLinear, simulate } from './colour.mjs';
import { solver } from './core.mjs';

test('the CIEDE2000 of the test gives the values published with the formula', () => {
  // Pairs 1, 2, 3, 7, 17, 25 and 34 of Sharma, Wu and Dalal's test data.
  const pairs = [
    [[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
    [[50, 3.1571, -77.2803], [50, 0, -82.7485], 2.8615],
    [[50, 2.8361, -74.02], [50, 0, -82.7485], 3.4412],
    [[50, 0, 0], [50, -1, 2], 2.3669],
    [[50, 2.5, 0], [73, 25, -18], 27.1492],
    [[60.2574, -34.0099, 36.2677], [60.4626, -34.1751, 39.4387], 1.2644],
    [[22.7233, 20.0904, -46.694], [23.0331, 14.973, -42.5619], 2.0373],
  ];
  for (const [a, b, expected] of pairs) assert.ok(Math.abs(deltaE2000(a, b) - expected) < 5e-5, `${a} ${b}: ${deltaE2000(a, b)}`);
});

test('24 colours, any two of them told apart in normal vision and with protanopia or deuteranopia', () => {
  assert.equal(PALETTE.length, 24);
  assert.equal(new Set(PALETTE).size, 24);
  const least = { normal: Infinity, protan: Infinity, deutan: Infinity };
  for (const vision of Object.keys(least)) {
    const labs = PALETTE.map((color) => labOfLinear(simulate(vision, hexToRgb(color))));
    for (let a = 0; a < labs.length; ++a) for (let b = a + 1; b < labs.length; ++b) least[vision] = Math.min(least[vision], deltaE2000(labs[a], labs[b]));
  }
  // A CIEDE2000 difference of about 1 is just noticeable; marks this far apart are told apart at a
  // glance, side by side on the stage.
  assert.ok(least.normal >= 12, `normal vision: ${least.normal}`);
  assert.ok(least.protan >= 7.5, `protanopia: ${least.protan}`);
  assert.ok(least.deutan >= 7.5, `deuteranopia: ${least.deutan}`);
});

test('each colour shows on the stage, and a mark’s label on it reads at WCAG’s 4.5:1', () => {
  const stage = hexToRgb('#fbfaf7');
  for (const color of PALETTE) {
    assert.ok(contrast(hexToRgb(color), stage) >= 2.5, `${color} on the stage: ${contrast(hexToRgb(color), stage)}`);
    const label = textColorOn(color);
    assert.ok(contrast(hexToRgb(label), hexToRgb(color)) >= 4.5, `${label} on ${color}`);
  }
  assert.equal(textColorOn('#fff'), '#000000');
  assert.equal(textColorOn('#000'), '#ffffff');
});

test('marks carry initials, or the dancer’s number when it has no name', () => {
  const piece = withDefaults({
    start: Array.from({ length: 5 }, () => [0, 0]),
    end: Array.from({ length: 5 }, () => [0, 0]),
    dancers: [{ name: 'Ana María López' }, { name: 'ben' }, { name: '' }, { name: '  Zoë  ' }, { name: '李 小龙' }],
  });
  assert.deepEqual([0, 1, 2, 3, 4].map((i) => dancerLabel(piece, i)), ['AL', 'Be', '3', 'Zo', '李小']);
});

test('a name typed in is judged by the core: at most 100 characters, none of them a control character', () => {
  const problem = (name) => nameProblem(solver, name);
  assert.equal(problem('Ana “the first” ✓'), '');
  assert.equal(problem('x'.repeat(100)), '');
  assert.equal(problem('😀'.repeat(100)), '', 'characters, not UTF-16 units');
  assert.equal(problem('x'.repeat(101)), 'at most 100 characters');
  for (const control of ['\n', '\t', '\u0000', '\u001b', '\u007f', '\u0085'])
    assert.equal(problem(`a${control}b`), 'cannot hold control characters (such as tabs or line breaks)', JSON.stringify(control));
  assert.equal(problem('no\u00a0break'), '', 'a no-break space is no control character');
});

test('a new section takes a colour no other dancer shows, given or the palette’s own', () => {
  const piece = withDefaults({ start: [[0, 0], [1, 1]], end: [[0, 0], [1, 1]], dancers: [{ color: PALETTE[0] }, { color: PALETTE[1].toUpperCase() }] });
  assert.equal(sectionColor(piece, []), PALETTE[2]);
  // Eight dancers without colours show the palette's first eight: a section of dancers 5 to 8 (4 to
  // 7 from 0) takes none of the colours dancers 1 to 4 show, their own first five being free again.
  const eight = withDefaults({ start: Array.from({ length: 8 }, (_, i) => [i, 0]), end: Array.from({ length: 8 }, (_, i) => [i, 1]) });
  assert.equal(sectionColor(eight, [4, 5, 6, 7]), PALETTE[4]);
  assert.equal(sectionColor(eight, [0]), PALETTE[0], 'a dancer’s own colour, shown by nobody else');
  // Thirty dancers show every colour: the section takes one the fewest others show. Without 25 and
  // 26 (24, 25 from 0), dancers 27 to 30 show PALETTE[2..5] a second time, the rest once each.
  const thirty = withDefaults({ start: Array.from({ length: 30 }, (_, i) => [i, 0]), end: Array.from({ length: 30 }, (_, i) => [i, 1]) });
  assert.equal(sectionColor(thirty, [24, 25]), PALETTE[0]);
  assert.equal(sectionColor(thirty, [0, 1, 24, 25]), PALETTE[0], 'shown by nobody else now');
  assert.equal(sectionColor(thirty, [1, 25]), PALETTE[1], 'the two dancers who showed it are the section');
});
