// SPDX-License-Identifier: MIT
// library.js: the last pieces worked on, kept in this browser (local storage), so that a reload, a
// closed tab or a damaged link never loses work. Each piece is one entry under a key of its own,
// {format: 'samba-library', title, saved (ms since 1970), dancers, link (share.js's fragment)}: a
// damaged entry (not JSON, or not of that shape) spoils only itself, and is listed as damaged, never
// dropped unseen; only the user deletes it. At most MOST_KEPT pieces are kept: keeping one more
// drops the one saved longest ago. Storage that is missing or full is said, not thrown.
const PREFIX = 'samba-studio-piece:';
const FORMAT = 'samba-library';
export const MOST_KEPT = 20;

function storage() {
  try {
    return globalThis.localStorage ?? null;
  } catch {
    return null; // storage refused (a privacy setting)
  }
}

// An entry's stored text as {id, title, saved, dancers, link}, or {id, damaged: why}.
function readEntry(id, text) {
  let value;
  try {
    value = JSON.parse(text);
  } catch {
    return { id, damaged: 'its stored text is not readable' };
  }
  const valid =
    value?.format === FORMAT &&
    typeof value.title === 'string' &&
    Number.isFinite(value.saved) &&
    Number.isInteger(value.dancers) &&
    typeof value.link === 'string' &&
    value.link.startsWith('#c=');
  if (!valid) return { id, damaged: 'its stored data is not that of a piece' };
  return { id, title: value.title, saved: value.saved, dancers: value.dancers, link: value.link };
}

export class Library {
  constructor(store = storage()) {
    this.store = store;
  }

  get available() {
    return this.store !== null;
  }

  // A fresh id for a piece opened or made.
  static newId() {
    return `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`;
  }

  // Every entry, the most recently saved first; damaged ones last.
  list() {
    if (!this.store) return [];
    const entries = [];
    for (let k = 0; k < this.store.length; ++k) {
      const key = this.store.key(k);
      if (key?.startsWith(PREFIX)) entries.push(readEntry(key.slice(PREFIX.length), this.store.getItem(key)));
    }
    return entries.sort((a, b) => (a.damaged ? 1 : 0) - (b.damaged ? 1 : 0) || (b.saved ?? 0) - (a.saved ?? 0) || (a.id < b.id ? -1 : 1));
  }

  get(id) {
    const text = this.store?.getItem(PREFIX + id);
    return text === null || text === undefined ? null : readEntry(id, text);
  }

  // Keeps the piece `id` as it stands; returns "" or why it could not be kept.
  keep(id, { title, dancers, link }) {
    if (!this.store) return 'this browser keeps no pieces for this page (its storage is off)';
    const text = JSON.stringify({ format: FORMAT, title, saved: Date.now(), dancers, link });
    const others = this.list().filter((entry) => entry.id !== id && !entry.damaged);
    // The oldest go first when there are too many, or when the storage is full.
    for (const old of others.slice(MOST_KEPT - 1)) this.remove(old.id);
    for (;;) {
      try {
        this.store.setItem(PREFIX + id, text);
        return '';
      } catch {
        const oldest = this.list().filter((entry) => entry.id !== id && !entry.damaged).at(-1);
        if (!oldest) return 'the browser’s storage for this page is full';
        this.remove(oldest.id);
      }
    }
  }

  rename(id, title) {
    const entry = this.get(id);
    if (!entry || entry.damaged) return false;
    this.store.setItem(PREFIX + id, JSON.stringify({ format: FORMAT, title, saved: entry.saved, dancers: entry.dancers, link: entry.link }));
    return true;
  }

  remove(id) {
    this.store?.removeItem(PREFIX + id);
  }
}
