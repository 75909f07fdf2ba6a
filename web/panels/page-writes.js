// SPDX-License-Identifier: MIT
// page-writes.js: writes to the page that leave alone what already shows the value, and a wait for
// the page to be idle before writes that can wait. The same text written again still replaces the
// element's text, and the browser lays out and paints that part of the page once more: a panel
// rewritten with what it showed, on every drawing of playback, was repainted at every frame. A
// hundred rows of the roster rewritten on every change of names or colours laid the page out again.
export function setText(element, text) {
  if (element.textContent !== text) element.textContent = text;
}

export function setAttribute(element, name, value) {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

// A property of the element (value, title, disabled, hidden...).
export function setProperty(element, name, value) {
  if (element[name] !== value) element[name] = value;
}

// Resolves once the page is idle, or after `timeout` ms at most: requestIdleCallback where the
// browser has it; Safari has none, and there the next task after a short wait stands for it.
export const whenIdle = (timeout) =>
  new Promise((resolve) => {
    if (typeof requestIdleCallback === 'function') requestIdleCallback(resolve, { timeout });
    else setTimeout(resolve, Math.min(timeout, 50));
  });
