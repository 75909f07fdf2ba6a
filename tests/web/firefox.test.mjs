// SPDX-License-Identifier: MIT
// A second engine: Debian's Firefox ESR, driven by puppeteer-core over WebDriver BiDi, opens the
// page, computes the default example and an edit made with the keyboard (arrow keys, so that both
// engines make the very same piece whatever their layout), and its frames match Chromium's bit for
// bit; a link written in one engine opens the same piece in the other; a large crowd plays there
// too.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import puppeteer from 'puppeteer-core';

import { encodeFragment } from '../../web/io/share.js';
import { launch } from './harness.mjs';

let session;
let firefox;
before(async () => {
  session = await launch();
  firefox = await puppeteer.launch({ browser: 'firefox', executablePath: process.env.FIREFOX ?? '/usr/bin/firefox-esr', headless: true });
});
after(async () => {
  await firefox?.close();
  await session.close();
});

const settled = (page) =>
  page.evaluate(async () => {
    await window.sambaApp.ready;
    await window.sambaApp.settled();
  });

// The piece, its drawn frames as text (JSON writes every double so that it reads back to the same
// bits), and the link, after opening `url` and pressing `keys` on the stage.
async function run(page, url, keys) {
  const problems = [];
  page.on('pageerror', (error) => problems.push(String(error)));
  await page.goto(url);
  await page.waitForFunction(() => window.sambaApp !== undefined);
  await settled(page);
  const opened = await page.evaluate(() => JSON.stringify(window.sambaApp.result().frames));
  await page.focus('#stage');
  for (const key of keys) await page.keyboard.press(key);
  await settled(page);
  return {
    opened,
    piece: await page.evaluate(() => JSON.stringify(window.sambaApp.state())),
    frames: await page.evaluate(() => JSON.stringify(window.sambaApp.result().frames)),
    link: await page.evaluate(() => location.hash),
    problems,
  };
}

const KEYS = ['n', 'n', 'ArrowRight', 'ArrowRight', 'ArrowDown', 'ArrowRight'];

test('Firefox computes the default example and an edit with the same bits as Chromium', async () => {
  const chromiumContext = await session.browser.newContext({ viewport: { width: 1200, height: 800 } });
  const inChromium = await run(await chromiumContext.newPage(), session.url, KEYS);
  const firefoxContext = await firefox.createBrowserContext();
  const firefoxPage = await firefoxContext.newPage();
  await firefoxPage.setViewport({ width: 1200, height: 800 });
  const inFirefox = await run(firefoxPage, session.url, KEYS);
  try {
    assert.deepEqual(inFirefox.problems, []);
    assert.equal(inFirefox.opened, inChromium.opened, 'the default example');
    assert.equal(inFirefox.piece, inChromium.piece, 'the same edit');
    assert.notEqual(inFirefox.frames, inFirefox.opened, 'the edit changed the paths');
    assert.equal(inFirefox.frames, inChromium.frames, 'the edited piece');
    // Chromium's link opened in Firefox.
    const linked = await firefoxContext.newPage();
    await linked.goto(session.url + inChromium.link);
    await linked.waitForFunction(() => window.sambaApp !== undefined);
    await settled(linked);
    assert.equal(await linked.evaluate(() => JSON.stringify(window.sambaApp.state())), inChromium.piece);
    assert.equal(await linked.evaluate(() => JSON.stringify(window.sambaApp.result().frames)), inChromium.frames);
  } finally {
    await firefoxContext.close();
    await chromiumContext.close();
  }
});

// Opens each example from the menu and gives back its piece as text, and for the last its drawn
// frames and what the Advanced panel tells. Chromium's page is Playwright's, Firefox's Puppeteer's:
// each picks from the menu and reads the panel its own way.
async function openExamples(page, ids) {
  await page.goto(session.url);
  await page.waitForFunction(() => window.sambaApp !== undefined);
  await settled(page);
  const pieces = [];
  for (const id of ids) {
    await (page.selectOption ? page.selectOption('#example', id) : page.select('#example', id));
    await settled(page);
    pieces.push(await page.evaluate(() => JSON.stringify(window.sambaApp.state())));
  }
  await page.click('#advanced summary');
  const seen = await page.evaluate(() => ({
    isolated: crossOriginIsolated,
    cores: navigator.hardwareConcurrency,
    frames: JSON.stringify(window.sambaApp.result().frames),
    told: document.getElementById('stats').textContent,
  }));
  return { ...seen, pieces };
}

// Every example is made by the page (rings and the heart with Math.sin and Math.cos, whose last bit
// differs between engines); each must be the very same piece in both. The last, the drone show, is
// solved on every core where the page is cross-origin isolated (threads.test.mjs), to the same bits.
test('every example is the same piece in Firefox as in Chromium, and the 1000 drones solve on its cores to the same bits', { timeout: 300000 }, async () => {
  const chromiumContext = await session.browser.newContext({ viewport: { width: 1200, height: 800 } });
  const chromiumPage = await chromiumContext.newPage();
  await chromiumPage.goto(session.url);
  await chromiumPage.waitForFunction(() => window.sambaApp !== undefined);
  await settled(chromiumPage);
  const ids = await chromiumPage.evaluate(() => [...document.querySelectorAll('#example option')].map((option) => option.value).filter((id) => id && id !== 'drone-show'));
  ids.push('drone-show');
  const firefoxContext = await firefox.createBrowserContext();
  try {
    const inChromium = await openExamples(chromiumPage, ids);
    const firefoxPage = await firefoxContext.newPage();
    await firefoxPage.setViewport({ width: 1200, height: 800 });
    const problems = [];
    firefoxPage.on('pageerror', (error) => problems.push(String(error)));
    const inFirefox = await openExamples(firefoxPage, ids);
    assert.deepEqual(problems, []);
    assert.ok(ids.length >= 10, `${ids.length} examples`);
    ids.forEach((id, k) => assert.equal(inFirefox.pieces[k], inChromium.pieces[k], id));
    assert.equal(JSON.parse(inFirefox.pieces.at(-1)).start.length, 1000);
    assert.equal(inFirefox.isolated, true, 'the page is cross-origin isolated in Firefox');
    if (inFirefox.cores > 1) assert.match(inFirefox.told, / on \d threads$/);
    assert.equal(inFirefox.frames, inChromium.frames);
  } finally {
    await firefoxContext.close();
    await chromiumContext.close();
  }
});

test('in Firefox a broken link is told and the piece kept, and a failing worker recovers', async () => {
  const context = await firefox.createBrowserContext();
  try {
    const page = await context.newPage();
    await page.goto(`${session.url}#c=AAAA-broken`);
    await page.waitForFunction(() => window.sambaApp !== undefined);
    await settled(page);
    const status = () => page.evaluate(() => document.getElementById('status').textContent);
    assert.match(await status(), /This link cannot be opened: the link is damaged/);
    await page.focus('#stage');
    await page.keyboard.press('n');
    const good = await page.evaluate(() => JSON.stringify(window.sambaApp.result()));
    await page.evaluate(() => window.sambaApp.forceSolverFault('throw'));
    await page.keyboard.press('ArrowRight');
    await settled(page);
    assert.match(await status(), /The paths cannot be computed: the solver stopped with an error/);
    assert.equal(await page.evaluate(() => JSON.stringify(window.sambaApp.result())), good, 'the drawing is kept');
    await page.evaluate(() => window.sambaApp.forceSolverFault(null));
    await page.keyboard.press('ArrowRight');
    await settled(page);
    const { end, frames } = await page.evaluate(() => ({ end: window.sambaApp.state().end, frames: window.sambaApp.result().frames }));
    assert.deepEqual(frames.at(-1), end, 'the next edit is computed');
  } finally {
    await context.close();
  }
});

// A new user's work in Firefox: a title typed in, an edit, a damaged link pasted, a reload: the
// piece (and its title) comes back from the pieces kept in the browser.
test('in Firefox a titled piece survives a damaged link and a reload', async () => {
  const context = await firefox.createBrowserContext();
  try {
    const page = await context.newPage();
    await page.goto(session.url);
    await page.waitForFunction(() => window.sambaApp !== undefined);
    await settled(page);
    await page.click('#title', { count: 3 });
    await page.keyboard.type('Winter show');
    await page.keyboard.press('Enter');
    await page.focus('#stage');
    await page.keyboard.press('n');
    await page.keyboard.press('ArrowDown');
    await settled(page);
    const piece = await page.evaluate(() => JSON.stringify(window.sambaApp.state()));
    assert.equal(JSON.parse(piece).title, 'Winter show');
    await page.evaluate(() => {
      location.hash = '#c=this-link-is-damaged';
    });
    await page.waitForFunction(() => document.getElementById('status').textContent.startsWith('This link cannot be opened'));
    await page.reload();
    await page.waitForFunction(() => window.sambaApp !== undefined);
    await settled(page);
    assert.equal(await page.evaluate(() => JSON.stringify(window.sambaApp.state())), piece);
    assert.equal(await page.$eval('#title', (input) => input.value), 'Winter show');
  } finally {
    await context.close();
  }
});

// A crowd of 2500 dancers, opened from a link: Firefox shows only the roster's rows in view, each
// telling its place in the list, and plays the crowd, its dancers drawn in pixels, with no error.
test('in Firefox a large crowd shows the roster rows in view and plays', { timeout: 120000 }, async () => {
  const start = [];
  const end = [];
  for (let i = 0; i < 2500; ++i) {
    const [x, y] = [50 * (i % 50), 50 * Math.floor(i / 50)];
    start.push([x, y]);
    end.push([300 + 0.9 * x + 0.2 * y, 100 - 0.2 * x + 0.9 * y]);
  }
  const fragment = await encodeFragment({ start, end, settings: { motion: 'linear' } });
  const context = await firefox.createBrowserContext();
  try {
    const page = await context.newPage();
    await page.setViewport({ width: 1200, height: 800 });
    const problems = [];
    page.on('pageerror', (error) => problems.push(String(error)));
    await page.goto(session.url + fragment);
    await page.waitForFunction(() => window.sambaApp !== undefined);
    await settled(page);
    const rows = await page.evaluate(() => [...document.querySelectorAll('#roster-list .dancer')].map((row) => [row.getAttribute('aria-posinset'), row.getAttribute('aria-setsize')]));
    assert.ok(rows.length > 0 && rows.length < 100, `${rows.length} rows`);
    assert.deepEqual(rows, rows.map((_, k) => [String(k + 1), '2500']));
    await page.focus('#stage');
    await page.keyboard.press(' ');
    await new Promise((resolve) => setTimeout(resolve, 600));
    await page.keyboard.press(' ');
    await settled(page);
    const { time, drawn } = await page.evaluate(() => ({ time: window.sambaApp.selection().time, drawn: window.sambaApp.stats().drawings.filter(({ time: t }) => t > 0).length }));
    assert.ok(time > 0 && time < 1, `paused at ${time}`);
    assert.ok(drawn >= 3, `${drawn} drawings in motion`);
    // The dancers between formations are drawn: squares of their colours at their places.
    const place = await page.evaluate(() => window.sambaApp.positionAt(0, window.sambaApp.selection().time));
    const [x, y] = await page.evaluate((p) => window.sambaApp.toScreen(p), place);
    const colour = await page.evaluate(([px, py]) => {
      const canvas = document.getElementById('stage');
      const box = canvas.getBoundingClientRect();
      const ratio = canvas.width / box.width;
      return [...canvas.getContext('2d').getImageData(Math.round((px - box.left) * ratio), Math.round((py - box.top) * ratio), 1, 1).data].slice(0, 3);
    }, [x, y]);
    assert.deepEqual(colour, [0x22, 0x00, 0xee], 'dancer 1 in its colour');
    assert.deepEqual(problems, []);
  } finally {
    await context.close();
  }
});
