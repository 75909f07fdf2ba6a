// SPDX-License-Identifier: MIT
// library-dialog.js: "Your pieces…": the pieces kept in this browser (library.js), the most recent
// first, each with its title (typed in to rename it), how many dancers and when it was last kept,
// and buttons to open or delete it. A damaged entry is listed as damaged, with a button that
// deletes it. Titles are the user's text and reach the page as text only.
export function attachLibraryDialog(elements, library, pieces, retitleOpen) {
  const { libraryDialog: dialog, libraryList: list, library: button } = elements;

  function row(entry) {
    const item = document.createElement('li');
    item.className = entry.damaged ? 'kept damaged' : 'kept';
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.textContent = 'Delete';
    remove.addEventListener('click', () => {
      library.remove(entry.id);
      render();
      (list.querySelector('button') ?? dialog.querySelector('button[value=close]')).focus();
    });
    if (entry.damaged) {
      const what = document.createElement('span');
      what.className = 'what';
      what.textContent = `A damaged piece: ${entry.damaged}. It cannot be opened.`;
      remove.setAttribute('aria-label', 'Delete the damaged piece');
      item.append(what, remove);
      return item;
    }
    const title = document.createElement('input');
    title.type = 'text';
    title.className = 'kept-title';
    title.value = entry.title;
    title.placeholder = 'Untitled piece';
    title.setAttribute('aria-label', `Title of the piece kept ${new Date(entry.saved).toLocaleString()}`);
    title.addEventListener('change', () => {
      const renamed = title.value.trim();
      if (!library.rename(entry.id, renamed)) return;
      if (entry.id === pieces.id) retitleOpen(renamed);
      render();
    });
    title.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        title.dispatchEvent(new Event('change'));
      }
    });
    const what = document.createElement('span');
    what.className = 'what';
    what.textContent = `${entry.dancers} ${entry.dancers === 1 ? 'dancer' : 'dancers'}, kept ${new Date(entry.saved).toLocaleString()}${entry.id === pieces.id ? ' (open now)' : ''}`;
    const open = document.createElement('button');
    open.type = 'button';
    open.textContent = 'Open';
    open.setAttribute('aria-label', `Open “${entry.title || 'Untitled piece'}”`);
    open.addEventListener('click', async () => {
      dialog.close();
      if (!(await pieces.openKept(entry.id))) render();
    });
    remove.setAttribute('aria-label', `Delete “${entry.title || 'Untitled piece'}” from this browser`);
    item.append(title, what, open, remove);
    return item;
  }

  function render() {
    const entries = library.list();
    if (entries.length === 0) {
      const empty = document.createElement('li');
      empty.textContent = library.available ? 'No piece is kept yet: a piece is kept here once you edit it.' : 'This browser keeps no pieces for this page (its storage is off).';
      list.replaceChildren(empty);
      return;
    }
    list.replaceChildren(...entries.map(row));
  }

  button.addEventListener('click', () => {
    render();
    dialog.showModal();
  });
}
