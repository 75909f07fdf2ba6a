// SPDX-License-Identifier: MIT
// roster.js: the dancers beside the stage. One row per dancer: its mark (colour and initials or
// number: a button that selects it, shift-click adds it to the selection), its name (saved on
// change: Enter, Tab or a click elsewhere alike; Enter goes on to the next dancer's name, Escape
// takes the typing back and returns to the stage; typing a name selects nobody, so that the
// selection is only ever what was clicked or chosen), its colour and a button that removes it. Sections: the dancers that share a colour,
// selected or recoloured together. And the table of every dancer's places, for screen readers.
import { dancerColor, dancerLabel, dancerName } from '../piece/dancers.js';
import { formationName } from '../piece/editor.js';
import { formationsInOrder, placesOf } from '../piece/state.js';
import { rules } from '../solver/rules.js';
import { textColorOn } from '../stage/render.js';
import { composing } from './keyboard.js';
import { setAttribute, setProperty, setText, whenIdle } from './page-writes.js';

const SIX_DIGIT = /^#[0-9a-f]{6}$/i;

// A #rgb or #rgba colour as #rrggbb, for <input type="color"> (which knows no other form).
function sixDigit(color) {
  if (SIX_DIGIT.test(color)) return color.toLowerCase();
  if (color.length === 4 || color.length === 5) return `#${[...color.slice(1, 4)].map((d) => d + d).join('')}`.toLowerCase();
  return color.slice(0, 7).toLowerCase();
}

// drawn(): resolves once the edit's paths are computed and drawn; nameProblem(name): what the core
// says of a name typed in, "" when it takes it (rules.js).
export function attachRoster(elements, editor, drawn, nameProblem) {
  const { rosterList: list, rosterHeading: heading, sections, sectionList, places, stage } = elements;
  let shownDancers = null;

  function makeRow() {
    const row = document.createElement('div');
    row.className = 'dancer';
    row.setAttribute('role', 'listitem');
    const mark = document.createElement('button');
    mark.type = 'button';
    mark.className = 'mark';
    const name = document.createElement('input');
    name.type = 'text';
    name.className = 'name';
    name.maxLength = rules().limits.maxNameCharacters;
    name.autocomplete = 'off';
    name.spellcheck = false;
    const color = document.createElement('input');
    color.type = 'color';
    color.className = 'color';
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'remove';
    remove.textContent = '×';
    row.append(mark, name, color, remove);
    return row;
  }

  // The rows: one for each dancer of a piece of up to WINDOWED_FROM dancers; past that only those in
  // view exist (and OVERSCAN more each way, and the row with the focus and its neighbours, so that
  // Tab and Shift+Tab go on from row to row and the field typed in stays), each at its place in the
  // list by the space above it. Building and laying out the rows of 10,000 dancers held the page
  // for seconds, and every change of the address looked over all their fields (address.js). A row
  // tells a screen reader its dancer's place in the list (aria-posinset, aria-setsize); the table of
  // places below lists every dancer.
  const WINDOWED_FROM = 100;
  const OVERSCAN = 10;
  let rowHeight = 30; // CSS pixels, until a row has been measured
  let rowMeasured = false;
  const rows = new Map(); // dancer index: the row shown for it
  const spare = []; // rows out of the list, to reuse
  // The space of the rows after the last one shown (padding would count in the list's height).
  const tail = document.createElement('div');
  tail.setAttribute('role', 'none');
  tail.setAttribute('aria-hidden', 'true');
  list.append(tail);
  let pinned = null; // a dancer whose row must exist (its field is about to get the focus)

  const indexOf = (element) => {
    const row = element.closest('.dancer');
    return row ? row.dancerIndex : -1;
  };

  // The dancers whose rows are shown, in order.
  function wanted(n) {
    if (n <= WINDOWED_FROM) return Array.from({ length: n }, (_, i) => i);
    const shown = new Set();
    const first = Math.max(0, Math.floor(list.scrollTop / rowHeight) - OVERSCAN);
    const last = Math.min(n - 1, Math.ceil((list.scrollTop + list.clientHeight) / rowHeight) + OVERSCAN);
    for (let i = first; i <= last; ++i) shown.add(i);
    const focused = list.contains(document.activeElement) ? indexOf(document.activeElement) : -1;
    const kept = focused >= 0 ? [focused - 1, focused, focused + 1] : [];
    if (pinned !== null) kept.push(pinned);
    for (const i of kept) if (i >= 0 && i < n) shown.add(i);
    return [...shown].sort((a, b) => a - b);
  }

  // Shows the rows wanted: rows no longer wanted leave the list, the others stay where they are (a
  // row moved in the page would lose the focus), new ones go in before the next one wanted.
  function layRows() {
    const choreography = editor.choreography;
    const n = choreography.start.length;
    const want = wanted(n);
    const kept = new Set(want);
    for (const [i, row] of rows) {
      if (kept.has(i)) continue;
      row.remove();
      rows.delete(i);
      spare.push(row);
    }
    const selected = new Set(shownSelection ?? []);
    let next = tail;
    for (let k = want.length - 1; k >= 0; --k) {
      const i = want[k];
      let row = rows.get(i);
      if (!row) {
        row = spare.pop() ?? makeRow();
        row.dancerIndex = i;
        row.entry = null;
        rows.set(i, row);
        list.insertBefore(row, next);
        renderSelected(row, selected.has(i));
      }
      next = row;
      setProperty(row.style, 'marginTop', `${(i - (k > 0 ? want[k - 1] : -1) - 1) * rowHeight}px`);
      if (row.entry !== choreography.dancers[i] || row.single !== (n === 1)) renderRow(row, i);
    }
    setProperty(tail.style, 'height', `${(n - 1 - (want.at(-1) ?? -1)) * rowHeight}px`);
    if (!rowMeasured && want.length > 0) {
      const height = rows.get(want[0]).getBoundingClientRect().height;
      if (height > 0) {
        rowMeasured = true;
        if (height !== rowHeight) {
          rowHeight = height;
          layRows();
        }
      }
    }
  }

  let layoutRequested = false;
  const requestLayout = () => {
    if (layoutRequested) return;
    layoutRequested = true;
    requestAnimationFrame(() => {
      layoutRequested = false;
      layRows();
    });
  };
  list.addEventListener('scroll', requestLayout, { passive: true });
  new ResizeObserver(requestLayout).observe(list);

  // Scrolls dancer i's row into view, and shows it.
  function showRow(i) {
    if (editor.dancerCount > WINDOWED_FROM) {
      const top = i * rowHeight;
      if (top < list.scrollTop || top + rowHeight > list.scrollTop + list.clientHeight) list.scrollTop = top - (list.clientHeight - rowHeight) / 2;
    }
    pinned = i;
    layRows();
    pinned = null;
    return rows.get(i);
  }

  let shownSelection = null; // the selection the rows show

  // Row i written for its dancer. A row whose entry (row.entry) is the dancer's (edits share what
  // they do not change) is up to date, unless a piece of one dancer became one of two or back (the
  // remove buttons).
  function renderRow(row, i) {
    const choreography = editor.choreography;
    const n = choreography.start.length;
    const [mark, name, color, remove] = row.children;
    const shown = dancerName(choreography, i);
    const fill = dancerColor(choreography, i);
    setText(mark, dancerLabel(choreography, i));
    if (mark.dataset.fill !== fill) {
      mark.dataset.fill = fill;
      mark.style.background = fill;
      mark.style.color = textColorOn(fill);
    }
    setAttribute(row, 'aria-posinset', String(i + 1));
    setAttribute(row, 'aria-setsize', String(n));
    // The name read out starts with what the button shows (its initials or number).
    setAttribute(mark, 'aria-label', `${dancerLabel(choreography, i)}: select ${shown}`);
    setProperty(mark, 'title', `Select ${shown} (shift-click: add to the selection)`);
    if (document.activeElement !== name) setProperty(name, 'value', choreography.dancers[i].name);
    setProperty(name, 'placeholder', `Dancer ${i + 1}`);
    setAttribute(name, 'aria-label', `Name of dancer ${i + 1}`);
    setProperty(color, 'value', sixDigit(fill));
    setAttribute(color, 'aria-label', `Colour of ${shown}`);
    setAttribute(remove, 'aria-label', `Remove ${shown} from the piece`);
    setProperty(remove, 'title', `Remove ${shown} from the piece`);
    setProperty(remove, 'disabled', n === 1);
    row.entry = choreography.dancers[i];
    row.single = n === 1;
  }

  function renderRows() {
    setText(heading, `Dancers (${editor.dancerCount})`);
    renderSections();
    layRows();
  }

  // The selection the rows show: playback and other changes that keep the selection (the editor
  // replaces the array when it changes) leave the rows untouched.
  function renderSelection() {
    if (editor.selection === shownSelection) return;
    shownSelection = editor.selection;
    const selected = new Set(editor.selection);
    rows.forEach((row, i) => renderSelected(row, selected.has(i)));
  }

  function renderSelected(row, selected) {
    if (row.classList.contains('selected') !== selected) row.classList.toggle('selected', selected);
    setAttribute(row.children[0], 'aria-pressed', String(selected));
  }

  // Sections: the colours given by hand, each with the dancers that have it.
  function renderSections() {
    const choreography = editor.choreography;
    const groups = new Map();
    choreography.dancers.forEach(({ color }, i) => {
      if (color) groups.set(color, [...(groups.get(color) ?? []), i]);
    });
    sections.hidden = groups.size === 0;
    sectionList.replaceChildren(
      ...[...groups].map(([color, members]) => {
        const item = document.createElement('li');
        const swatch = document.createElement('span');
        swatch.className = 'swatch';
        swatch.style.background = color;
        const count = document.createElement('span');
        count.textContent = `${members.length} ${members.length === 1 ? 'dancer' : 'dancers'}`;
        const select = document.createElement('button');
        select.type = 'button';
        select.textContent = 'Select';
        select.setAttribute('aria-label', `Select the section of ${members.length} (${members.map((i) => dancerName(choreography, i)).join(', ')})`);
        select.addEventListener('click', () => editor.select(members));
        const recolor = document.createElement('input');
        recolor.type = 'color';
        recolor.value = sixDigit(color);
        recolor.setAttribute('aria-label', 'Colour of the section');
        recolor.addEventListener('change', () => editor.recolor(members, recolor.value));
        const ungroup = document.createElement('button');
        ungroup.type = 'button';
        ungroup.textContent = 'Ungroup';
        ungroup.setAttribute('aria-label', 'Ungroup the section: its dancers take the palette’s colours again');
        ungroup.addEventListener('click', () => editor.recolor(members, ''));
        item.append(swatch, count, select, recolor, ungroup);
        return item;
      }),
    );
  }

  // The table of places: a row per dancer, a column per formation; only cells that change are
  // written. renderPlaces(first, count) writes the header and rows first to first + count - 1 and
  // drops the rows past the last dancer.
  const placeRows = [];
  function renderPlaces(first = 0, count = Infinity) {
    const choreography = editor.choreography;
    const order = formationsInOrder(choreography);
    const headers = ['Dancer', ...order.map((formation) => formationName(choreography, formation))];
    const headerRow = places.tHead.rows[0] ?? places.tHead.insertRow();
    while (headerRow.cells.length > headers.length) headerRow.lastElementChild.remove();
    headers.forEach((text, k) => {
      const cell = headerRow.cells[k] ?? headerRow.appendChild(Object.assign(document.createElement('th'), { scope: 'col' }));
      setText(cell, text);
    });
    const body = places.tBodies[0];
    const n = choreography.start.length;
    while (placeRows.length > n) placeRows.pop().remove();
    const columns = order.map((formation) => placesOf(choreography, formation));
    const end = Math.min(n, first + count);
    for (let i = first; i < end; ++i) {
      // The rows kept in a list of their own: body.rows[i] after a row is added searches the rows
      // from the first (10,000 rows took a second).
      const row = (placeRows[i] ??= body.insertRow());
      if (row.cells.length === 0) row.appendChild(Object.assign(document.createElement('th'), { scope: 'row' }));
      while (row.cells.length > columns.length + 1) row.lastElementChild.remove();
      while (row.cells.length < columns.length + 1) row.insertCell();
      setText(row.cells[0], dancerName(choreography, i));
      columns.forEach((column, k) => setText(row.cells[k + 1], `${Math.round(column[i][0])}, ${Math.round(column[i][1])}`));
    }
    return end;
  }

  // The table is for reading, not for the edit's own feedback: brought up to date once the edit is
  // drawn and the page is idle, PLACE_ROWS rows at a time for at most PLACES_MS a task (the thousand
  // rows of the drone show took 67 ms at once; 200 rows a task, up to 53 ms in a profile on a busy
  // machine). A later edit starts the table over.
  const PLACE_ROWS = 50;
  const PLACES_MS = 8;
  const idle = () => whenIdle(500);
  let placesPending = false;
  let placesRun = 0;
  const schedulePlaces = () => {
    if (placesPending) return;
    placesPending = true;
    drawn()
      .then(idle)
      .then(async () => {
        placesPending = false;
        const run = ++placesRun;
        let next = 0;
        while (run === placesRun) {
          const began = performance.now();
          do next = renderPlaces(next, PLACE_ROWS);
          while (next < editor.dancerCount && performance.now() - began < PLACES_MS);
          if (next >= editor.dancerCount) break;
          await idle();
        }
      });
  };

  editor.listen((changes) => {
    if (changes.choreography && editor.choreography.dancers !== shownDancers) {
      shownDancers = editor.choreography.dancers;
      renderRows();
      shownSelection = null;
      renderSelection();
    }
    if (changes.committed) schedulePlaces();
    if (changes.selection) renderSelection();
  });
  shownDancers = editor.choreography.dancers;
  renderRows();
  renderSelection();
  schedulePlaces();

  // The name typed in row i, saved when it differs; a refused name is taken back.
  function saveName(input) {
    const i = indexOf(input);
    if (i < 0 || i >= editor.dancerCount) return;
    const before = editor.choreography.dancers[i].name;
    if (input.value === before) return;
    if (editor.rename(i, input.value, nameProblem)) input.value = before;
  }

  list.addEventListener('change', (event) => {
    if (event.target.classList.contains('name')) saveName(event.target);
    if (event.target.classList.contains('color')) editor.recolor([indexOf(event.target)], event.target.value);
  });
  // The row with the focus and its neighbours are kept shown (wanted), so that Tab goes on from them.
  list.addEventListener('focusin', layRows);
  list.addEventListener('keydown', (event) => {
    // Enter and Escape while an input method composes (a name typed in kana, say) are the method's.
    if (!event.target.classList.contains('name') || composing(event)) return;
    if (event.key === 'Enter') {
      event.preventDefault();
      saveName(event.target);
      const i = indexOf(event.target);
      if (i + 1 < editor.dancerCount) showRow(i + 1).querySelector('.name').focus();
      else event.target.select();
    } else if (event.key === 'Escape') {
      event.target.value = editor.choreography.dancers[indexOf(event.target)].name;
      stage.focus();
    }
  });
  list.addEventListener('click', (event) => {
    const button = event.target.closest('button');
    if (!button) return;
    const i = indexOf(button);
    if (button.classList.contains('mark')) {
      if (event.shiftKey) editor.toggle(i);
      else editor.select([i]);
    } else if (button.classList.contains('remove')) {
      editor.deleteDancer(i);
      // The row is gone: the focus goes to the remove button of the dancer that took its place, else
      // of the one before it (a button, so that Ctrl+Z there undoes the removal).
      (rows.get(i) ?? rows.get(i - 1))?.querySelector('.remove').focus();
    }
  });

  return {
    // Puts the focus in dancer i's name field, to type its name.
    focusName(i) {
      if (i < 0 || i >= editor.dancerCount) return;
      const input = showRow(i).querySelector('.name');
      input.focus();
      input.select();
    },
  };
}

