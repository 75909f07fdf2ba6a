// SPDX-License-Identifier: MIT
// dancers.js: who the dancers are: their names as shown, the initials or numbers drawn inside their
// marks, their colours. Pure functions of a choreography (the rule a name follows is the core's,
// rules.js nameProblem).

// 24 colours, each told from every other by normal vision and by protanopia and deuteranopia
// (simulated after Machado, Oliveira and Fernandes 2009): the least CIEDE2000 difference of two of
// them is 12.8 in normal vision and 7.9 under either simulation, and each has at least 2.5:1 contrast
// against the stage. Chosen by farthest-point selection over the sRGB cube; the first six are the
// farthest apart (18.6 in normal vision, 15.1 under protanopia), since small pieces use them.
export const PALETTE = Object.freeze([
  '#2200ee', '#88aa55', '#882200', '#44aadd', '#cc3377', '#880077', '#4455ff', '#008888',
  '#ff6600', '#ee0033', '#8877ff', '#cc33bb', '#ff66cc', '#995500', '#0044aa', '#aa7766',
  '#883355', '#117799', '#66aa88', '#667744', '#554433', '#9988aa', '#336666', '#889999',
]);

export function dancerColor(choreography, i) {
  return choreography.dancers[i]?.color || PALETTE[i % PALETTE.length];
}

export function dancerName(choreography, i) {
  return choreography.dancers[i]?.name || `Dancer ${i + 1}`;
}

// What is drawn inside a dancer's marks: the initials of a named dancer (the first letters of its
// first and last words, or the first two letters of a one-word name), else its number.
export function dancerLabel(choreography, i) {
  const words = (choreography.dancers[i]?.name ?? '').trim().split(/\s+/u).filter(Boolean);
  if (words.length === 0) return String(i + 1);
  const letters = (word) => Array.from(word);
  if (words.length === 1) {
    const [first = '', second = ''] = letters(words[0]);
    return first.toLocaleUpperCase() + second;
  }
  return (letters(words[0])[0] + letters(words.at(-1))[0]).toLocaleUpperCase();
}

// The label of a group of dancers in a sentence: "Ana", "Ana and Ben", "3 dancers".
export function dancersPhrase(choreography, indices) {
  if (indices.length === 1) return dancerName(choreography, indices[0]);
  if (indices.length === 2) return `${dancerName(choreography, indices[0])} and ${dancerName(choreography, indices[1])}`;
  return `${indices.length} dancers`;
}

// A colour for a new section of the dancers `members`: the first of the palette that no other dancer
// shows (given by hand, or the palette's own for a dancer without one); where every colour is
// shown, the one fewest others show.
export function sectionColor(choreography, members) {
  const inSection = new Set(members);
  const shown = new Map(PALETTE.map((color) => [color, 0]));
  choreography.start.forEach((_, i) => {
    if (inSection.has(i)) return;
    const color = dancerColor(choreography, i).toLowerCase();
    if (shown.has(color)) shown.set(color, shown.get(color) + 1);
  });
  return PALETTE.reduce((best, color) => (shown.get(color) < shown.get(best) ? color : best));
}
