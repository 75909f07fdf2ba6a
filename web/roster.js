// roster.js: the dancers beside the stage. One row per dancer: its mark (colour and initials or
// number: a button that selects it, shift-click adds it to the selection), its name (saved on
// change: Enter, Tab or a click elsewhere alike; Enter goes on to the next dancer's name, Escape
// takes the typing back and returns to the stage; typing a name selects nobody, so that the
// selection is only ever what was clicked or chosen), its colour and a button that removes it. Sections: the dancers that share a colour,
// selected or recoloured together. And the table of every dancer's places, for screen readers.
import { formationName } from './editor.js';
import { MAX_NAME_LENGTH, dancerColor, dancerLabel, dancerName } from './dancers.js';
import { composing } from './keyboard.js';
import { setAttribute, setProperty, setText, whenIdle } from './page-writes.js';
import { textColorOn } from './render.js';
import { formationsInOrder, placesOf } from './state.js';

const SIX_DIGIT = /^#[0-9a-f]{6}$/i;

// A #rgb or #rgba colour as #rrggbb, for <input type="color"> (which knows no other form).
function sixDigit(color) {
  if (SIX_DIGIT.test(color)) return color.toLowerCase();
  if (color.length === 4 || color.length === 5) return `#${[...color.slice(1, 4)].map((d) => d + d).join('')}`.toLowerCase();
  return color.slice(0, 7).toLowerCase();
}

// drawn(): resolves once the edit's paths are computed and drawn.
export function attachRoster(elements, editor, drawn) {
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
    name.maxLength = MAX_NAME_LENGTH;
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

  // The rows in blocks of ROWS_PER_BLOCK (plain elements of no role between the list and its
  // items, so that assistive technology reads one list of dancers and each row as one of its items),
  // each block skipped by the browser while out of view (content-visibility: auto, style.css). Each
  // row its own such element cost the browser 9 to 13 ms of visibility checks and 6 to 9 ms of
  // painting in every frame of playback at 5000 dancers (a trace of the page), against under a
  // millisecond for 50 blocks.
  const ROWS_PER_BLOCK = 100;
  const ROW_HEIGHT = 30; // CSS pixels: a block's height until it has been drawn once
  const rowElements = [];

  function appendRow() {
    let block = list.lastElementChild;
    if (!block || block.children.length === ROWS_PER_BLOCK) {
      block = document.createElement('div');
      block.className = 'roster-block';
      list.append(block);
    }
    const row = block.appendChild(makeRow());
    block.style.containIntrinsicSize = `auto ${block.children.length * ROW_HEIGHT}px`;
    rowElements.push(row);
    return row;
  }

  function removeLastRow() {
    const row = rowElements.pop();
    const block = row.parentElement;
    row.remove();
    if (block.children.length === 0) block.remove();
  }

  const indexOf = (element) => rowElements.indexOf(element.closest('.dancer'));

  // The dancer entry each row shows: a row whose entry is the same object (edits share what they
  // do not change) is up to date, unless a piece of one dancer became one of two or back (the
  // remove buttons).
  let shownEntries = [];
  let shownSelection = null;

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
    shownEntries[i] = choreography.dancers[i];
  }

  // At most ROWS_PER_TASK rows are built or rewritten in one task, the rest in the tasks after:
  // building the thousand rows of the drone show at once held the page for 270 ms.
  const ROWS_PER_TASK = 100;
  let rest = null;

  function renderSomeRows(budget) {
    const choreography = editor.choreography;
    const n = choreography.start.length;
    while (rowElements.length > n) removeLastRow();
    shownEntries.length = Math.min(shownEntries.length, n);
    const selected = new Set(shownSelection ?? []);
    let written = 0;
    for (let i = 0; i < n && written < budget; ++i) {
      let row = rowElements[i];
      if (!row) {
        row = appendRow();
        renderSelected(row, selected.has(i));
      }
      if (shownEntries[i] === choreography.dancers[i]) continue;
      renderRow(row, i);
      ++written;
    }
    return rowElements.length === n && choreography.dancers.every((entry, i) => shownEntries[i] === entry);
  }

  function renderRows() {
    const n = editor.choreography.start.length;
    if ((shownEntries.length === 1) !== (n === 1)) shownEntries = [];
    setText(heading, `Dancers (${n})`);
    renderSections();
    clearTimeout(rest);
    continueRows();
  }

  function continueRows() {
    rest = null;
    if (!renderSomeRows(ROWS_PER_TASK)) rest = setTimeout(continueRows);
  }

  // Every row built now (the focus is about to go to one).
  function finishRows() {
    if (rest === null) return;
    clearTimeout(rest);
    rest = null;
    renderSomeRows(Infinity);
  }

  // The selection the rows show: playback and other changes that keep the selection (the editor
  // replaces the array when it changes) leave thousands of rows untouched.
  function renderSelection() {
    if (editor.selection === shownSelection) return;
    shownSelection = editor.selection;
    const selected = new Set(editor.selection);
    rowElements.forEach((row, i) => renderSelected(row, selected.has(i)));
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
    while (body.rows.length > n) body.lastElementChild.remove();
    const columns = order.map((formation) => placesOf(choreography, formation));
    const end = Math.min(n, first + count);
    for (let i = first; i < end; ++i) {
      const row = body.rows[i] ?? body.insertRow();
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
  renderPlaces();

  // The name typed in row i, saved when it differs; a refused name is taken back.
  function saveName(input) {
    const i = indexOf(input);
    if (i < 0 || i >= editor.dancerCount) return;
    const before = editor.choreography.dancers[i].name;
    if (input.value === before) return;
    if (editor.rename(i, input.value)) input.value = before;
  }

  list.addEventListener('change', (event) => {
    if (event.target.classList.contains('name')) saveName(event.target);
    if (event.target.classList.contains('color')) editor.recolor([indexOf(event.target)], event.target.value);
  });
  list.addEventListener('keydown', (event) => {
    // Enter and Escape while an input method composes (a name typed in kana, say) are the method's.
    if (!event.target.classList.contains('name') || composing(event)) return;
    if (event.key === 'Enter') {
      event.preventDefault();
      saveName(event.target);
      finishRows();
      const next = rowElements[indexOf(event.target) + 1]?.querySelector('.name');
      if (next) next.focus();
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
      (rowElements[i] ?? rowElements[i - 1])?.querySelector('.remove').focus();
    }
  });

  return {
    // Puts the focus in dancer i's name field, to type its name.
    focusName(i) {
      finishRows();
      const input = rowElements[i]?.querySelector('.name');
      if (!input) return;
      input.focus();
      input.select();
    },
  };
}

