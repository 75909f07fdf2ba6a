// SPDX-License-Identifier: MIT
// harness.mjs: what the browser tests share: the static server on a free port, Debian's Chromium
// driven by playwright-core, and a page of the app that records every page error, console error and
// non-finite number handed to the canvas (so a test can assert that none happened).
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { launchChromium } from '../../build-scripts/chromium.mjs';
import { startServer } from '../../build-scripts/serve.mjs';

// isolated: whether the server makes the page cross-origin isolated (serve.mjs), as it does unless
// told; args: more of Chromium's command-line flags.
export async function launch({ isolated = true, args = [] } = {}) {
  const { server, url } = await startServer({ port: 0, isolated });
  const browser = await launchChromium(args);
  return {
    url,
    browser,
    // The browser context that openApp lends to one app at a time (appContext).
    shared: null,
    sharedLent: false,
    close: async () => {
      await browser.close();
      await new Promise((resolve) => server.close(resolve));
    },
  };
}

// The context options of every app opened here. The service worker is kept out: it would take over
// every later page of a context and store each response again, and tests/web/offline.test.mjs, which
// tests it, opens its contexts itself.
const APP_CONTEXT = { viewport: { width: 1200, height: 800 }, serviceWorkers: 'block' };

// A browser context for one app, as {context, handle, page}: handle.close() ends the app's use of
// it and handle.newPage() opens another page there; page, where given, is the app's page, already
// open. An app opened with the default options borrows the session's one context while no other app
// has it, its storage for the page's origin cleared first (local storage, the pieces kept in the
// browser, caches): a new context costs about a third of an app's opening in CPU time, and the
// tests open a few hundred. Other apps get a context of their own.
async function appContext(session, contextOptions) {
  if (Object.keys(contextOptions).length > 0 || session.sharedLent) {
    const context = await session.browser.newContext({ ...APP_CONTEXT, ...contextOptions });
    return { context, handle: context };
  }
  session.sharedLent = true;
  session.shared ??= await session.browser.newContext(APP_CONTEXT);
  const context = session.shared;
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Storage.clearDataForOrigin', { origin: new URL(session.url).origin, storageTypes: 'all' });
  await cdp.detach();
  const handle = {
    newPage: () => context.newPage(),
    // Closes every page of the context (the app's and any it opened) and gives the context back.
    close: async () => {
      await Promise.all(context.pages().map((open) => open.close()));
      session.sharedLent = false;
    },
  };
  return { context, handle, page };
}

// Reports (as a console error) any drawing call given a non-finite number: no NaN may reach a drawing.
function guardCanvas() {
  const prototype = CanvasRenderingContext2D.prototype;
  for (const name of ['moveTo', 'lineTo', 'arc', 'fillRect', 'strokeRect', 'fillText']) {
    const original = prototype[name];
    prototype[name] = function guarded(...args) {
      if (args.some((arg) => typeof arg === 'number' && !Number.isFinite(arg))) console.error(`non-finite argument to ${name}: ${args.join(', ')}`);
      return original.apply(this, args);
    };
  }
}

// Opens the app (optionally with a fragment) on a fresh page, with fresh storage (appContext), and
// waits until its first choreography is computed and drawn. Returns {page, context, problems}:
// context.close() closes the app (and the pages it opened), context.newPage() opens another page
// beside it; problems lists page errors and console errors. initScript: a function run in the page
// before its own scripts.
export async function openApp(session, { fragment = '', contextOptions = {}, waitReady = true, initScript } = {}) {
  const lent = await appContext(session, contextOptions);
  const context = lent.handle;
  const page = lent.page ?? (await lent.context.newPage());
  const problems = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
  });
  await page.addInitScript(guardCanvas);
  if (initScript) await page.addInitScript(initScript);
  await page.goto(session.url + fragment);
  if (waitReady) await settle(page);
  return { page, context, problems };
}

// Resolves after the page has drawn `count` more animation frames.
export function animationFrames(page, count = 2) {
  return page.evaluate(
    (frames) =>
      new Promise((resolve) => {
        const step = (left) => (left === 0 ? resolve() : requestAnimationFrame(() => step(left - 1)));
        step(frames);
      }),
    count,
  );
}

export async function settle(page) {
  await page.waitForFunction(() => window.sambaApp !== undefined);
  await page.evaluate(() => window.sambaApp.ready);
  await page.evaluate(() => window.sambaApp.settled());
}

export const state = (page) => page.evaluate(() => window.sambaApp.state());
export const selection = (page) => page.evaluate(() => window.sambaApp.selection());
export const result = (page) => page.evaluate(() => window.sambaApp.result());
export const toScreen = (page, point) => page.evaluate((p) => window.sambaApp.toScreen(p), point);
export const statusText = (page) => page.locator('#status').textContent();

export async function loadExample(page, id) {
  await page.selectOption('#example', id);
  await settle(page);
}

// Six dancers from a line to a hexagon: the small piece a new user builds.
export const SIX = Object.freeze({
  start: [[150, 300], [250, 300], [350, 300], [450, 300], [550, 300], [650, 300]],
  end: [[400, 120], [520, 180], [520, 320], [400, 380], [280, 320], [280, 180]],
});

// A shift-click at a stage point.
export async function shiftClick(page, point) {
  await page.keyboard.down('Shift');
  await page.mouse.click(...(await toScreen(page, point)));
  await page.keyboard.up('Shift');
}

// The name field of dancer i (from 0) in the roster.
export const nameField = (page, i) => page.locator('#roster-list .name').nth(i);

// Opens a choreography file (text or an object) with the Open button's file input, and waits
// until it is computed and drawn.
export async function openFile(page, contents, name = 'piece.json') {
  const text = typeof contents === 'string' ? contents : JSON.stringify(contents);
  await page.setInputFiles('#open-file', { name, mimeType: 'application/json', buffer: Buffer.from(text) });
  await page.waitForFunction((expected) => document.getElementById('status').textContent.includes(expected), name);
  await settle(page);
}

// Clicks the stage where nothing is drawn: just inside the canvas's lower left corner (a fitted view
// keeps a margin around the stage and the places).
export async function clickEmptyStage(page) {
  const box = await page.locator('#stage').boundingBox();
  await page.mouse.click(box.x + 4, box.y + box.height - 4);
}

// Drags with the mouse from one stage point to another in `steps` pointer moves.
export async function mouseDrag(page, from, to, { steps = 10, whileDragging } = {}) {
  const [x0, y0] = await toScreen(page, from);
  const [x1, y1] = await toScreen(page, to);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x1, y1, { steps });
  if (whileDragging) await whileDragging();
  await page.mouse.up();
  await settle(page);
}

// Runs body on a fresh page of the app and fails on any page error, console error or non-finite
// drawing call.
export async function runApp(session, options, body) {
  const app = await openApp(session, options);
  try {
    await body(app);
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
}

// The colour of the canvas pixel under a page point, as [r, g, b].
export async function pixelAt(page, [x, y]) {
  return page.evaluate(([px, py]) => {
    const canvas = document.getElementById('stage');
    const box = canvas.getBoundingClientRect();
    const ratio = canvas.width / box.width;
    const data = canvas.getContext('2d').getImageData(Math.round((px - box.left) * ratio), Math.round((py - box.top) * ratio), 1, 1).data;
    return [data[0], data[1], data[2]];
  }, [x, y]);
}

// Where to look for a mark's fill, given its radius r (hit-test.js's markRadius: it shrinks as the
// view zooms out): its label (initials or number) is drawn at its centre, so a point below the
// label, inside the shape ('start', 'end', 'figure' or 'key'), in CSS pixels.
const FILL_OFFSETS = {
  start: (r) => [0, r / 2],
  end: (r) => [0, r / 2 + 1.5],
  figure: (r) => [0, r / 2 + 1.5],
  key: (r) => [-0.64 * r, 0.45 * r],
};

// The colour of a dancer's mark of `kind` drawn at a stage point, as [r, g, b].
export async function markPixel(page, point, kind) {
  const [x, y] = await toScreen(page, point);
  const radius = await page.evaluate(async () => {
    const { markRadius } = await import('./stage/hit-test.js');
    return markRadius(window.sambaApp.view().scale);
  });
  const [dx, dy] = FILL_OFFSETS[kind](radius);
  return pixelAt(page, [x + dx, y + dy]);
}

// The colour the page gives dancer i, as [r, g, b].
export async function dancerRgb(page, i) {
  const color = await page.evaluate(async (dancer) => {
    const { dancerColor } = await import('./piece/dancers.js');
    return dancerColor(window.sambaApp.state(), dancer);
  }, i);
  return color.match(/[0-9a-f]{2}/gi).slice(0, 3).map((hex) => parseInt(hex, 16));
}

// Opens the "Advanced" panel (the solver's settings and the convergence plot) as a user does.
export async function openAdvanced(page) {
  if (!(await page.locator('#advanced').evaluate((details) => details.open))) await page.click('#advanced summary');
}

// Dancer i's place at time t on the drawn choreography, as the page interpolates it.
export const placeAt = (page, i, t) => page.evaluate(([dancer, time]) => window.sambaApp.positionAt(dancer, time), [i, t]);

// Stage coordinates equal to drawing precision.
export const close = (a, b, tolerance = 0.75) => Math.abs(a - b) <= tolerance;
export const near = (p, q, tolerance = 0.75) => close(p[0], q[0], tolerance) && close(p[1], q[1], tolerance);

const CLI = new URL('../../build/native/samba-choreo', import.meta.url).pathname;

// `samba-choreo check` of a choreography, as a user would run it on the piece saved: its exit status
// and its JSON (the checks and the separation proof).
export async function cliCheck(choreography) {
  const file = join(await mkdtemp(join(tmpdir(), 'samba-check-')), 'piece.json');
  await writeFile(file, JSON.stringify(choreography));
  try {
    return { status: 0, out: JSON.parse(execFileSync(CLI, ['check', file], { encoding: 'utf8' })) };
  } catch (error) {
    return { status: error.status, out: JSON.parse(error.stdout) };
  }
}
