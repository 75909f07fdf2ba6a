// SPDX-License-Identifier: MIT
// webkit.test.mjs: the third engine, WebKit (Safari's), through Debian's WebKitWebDriver driving
// WebKitGTK's MiniBrowser under Xvfb, over W3C WebDriver with plain HTTP requests: the page opens
// and computes the default example with the very bits Chromium computes; a dancer dragged with the
// pointer moves as far as the pointer did; the link WebKit writes opens the same piece in Chromium,
// with the same frames, and Chromium's link opens it in WebKit.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { after, before, test } from 'node:test';

import { launch, settle } from './harness.mjs';

const MINIBROWSER = process.env.MINIBROWSER ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

let session;
let driver; // the WebKitWebDriver process (under xvfb-run), a group of its own
let base; // its address
let webkit; // the WebDriver session's address

const freePort = () =>
  new Promise((resolve, reject) => {
    const server = createServer();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });

// A WebDriver command: its value, or a thrown error with the driver's message.
async function command(method, path, body) {
  const response = await fetch(`${path.startsWith('http') ? '' : webkit}${path}`, {
    method,
    headers: { 'content-type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const { value } = await response.json();
  if (!response.ok) throw new Error(`WebDriver ${method} ${path}: ${value?.error}: ${value?.message}`);
  return value;
}

// Runs `body` (a function's source, given `args`) in the page and resolves to what it resolves to.
const run = (body, ...args) =>
  command('POST', '/execute/async', {
    script: `const done = arguments[arguments.length - 1]; Promise.resolve((${body})(...Array.from(arguments).slice(0, -1))).then((value) => done({ value }), (error) => done({ error: String(error) }));`,
    args,
  }).then(({ value, error }) => {
    if (error) throw new Error(error);
    return value;
  });

const settledWebKit = () => run(`async () => { await window.sambaApp.ready; await window.sambaApp.settled(); }`);

async function openWebKit(url) {
  await command('POST', '/url', { url });
  for (let tries = 0; tries < 200; ++tries) {
    if (await command('POST', '/execute/sync', { script: 'return window.sambaApp !== undefined && window.sambaApp.ready !== undefined;', args: [] })) break;
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  await settledWebKit();
}

const pieceAndFrames = () => run(`() => ({ piece: JSON.stringify(window.sambaApp.state()), frames: JSON.stringify(window.sambaApp.result().frames), link: location.hash })`);

async function waitForDriver() {
  for (let tries = 0; tries < 300; ++tries) {
    try {
      const response = await fetch(`${base}/status`);
      if (response.ok && (await response.json()).value?.ready) return;
    } catch {
      // not listening yet
    }
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  throw new Error('WebKitWebDriver did not start');
}

before(async () => {
  session = await launch();
  const port = await freePort();
  base = `http://127.0.0.1:${port}`;
  driver = spawn('xvfb-run', ['-a', 'WebKitWebDriver', `--port=${port}`], { detached: true, stdio: 'ignore' });
  await waitForDriver();
  const { sessionId } = await command('POST', `${base}/session`, {
    capabilities: { alwaysMatch: { 'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] } } },
  });
  webkit = `${base}/session/${sessionId}`;
  await command('POST', '/window/rect', { width: 1200, height: 800 }).catch(() => {});
});

after(async () => {
  if (webkit) await command('DELETE', '').catch(() => {});
  if (driver) {
    try {
      process.kill(-driver.pid, 'SIGTERM');
    } catch {
      // already gone
    }
  }
  await session.close();
});

// The same, in Chromium: the page at `url`, settled.
async function inChromium(url) {
  const context = await session.browser.newContext({ viewport: { width: 1200, height: 800 } });
  const page = await context.newPage();
  await page.goto(url);
  await settle(page);
  const found = await page.evaluate(() => ({ piece: JSON.stringify(window.sambaApp.state()), frames: JSON.stringify(window.sambaApp.result().frames), link: location.hash, isolated: crossOriginIsolated }));
  await context.close();
  return found;
}

test('WebKit opens the page and computes the default example with Chromium’s very bits', { timeout: 240000 }, async () => {
  await openWebKit(session.url);
  const opened = await pieceAndFrames();
  assert.equal(await run(`() => crossOriginIsolated`), true, 'cross-origin isolated, as served');
  const chromium = await inChromium(session.url);
  assert.equal(opened.piece, chromium.piece, 'the same piece');
  assert.equal(opened.frames, chromium.frames, 'the same frames, bit for bit');
});

test('in WebKit a dancer dragged with the pointer moves as far as the pointer; its link opens the same piece and bits in Chromium, and back', { timeout: 240000 }, async () => {
  await openWebKit(session.url);
  const before = JSON.parse((await pieceAndFrames()).piece);
  // The end place of dancer 1, dragged 40 px right and 25 px down (the End formation edited).
  await run(`() => document.getElementById('go-end').click()`);
  await settledWebKit();
  const { from, scale } = await run(`() => ({ from: window.sambaApp.toScreen(window.sambaApp.state().end[0]), scale: window.sambaApp.view().scale })`);
  const [x, y] = from.map(Math.round);
  await command('POST', '/actions', {
    actions: [
      {
        type: 'pointer',
        id: 'mouse',
        parameters: { pointerType: 'mouse' },
        actions: [
          { type: 'pointerMove', origin: 'viewport', x, y, duration: 0 },
          { type: 'pointerDown', button: 0 },
          ...Array.from({ length: 5 }, (_, k) => ({ type: 'pointerMove', origin: 'viewport', x: x + 8 * (k + 1), y: y + 5 * (k + 1), duration: 20 })),
          { type: 'pointerUp', button: 0 },
        ],
      },
    ],
  });
  await command('DELETE', '/actions');
  await settledWebKit();
  const dragged = await pieceAndFrames();
  const moved = JSON.parse(dragged.piece).end[0];
  const expected = [before.end[0][0] + (x + 40 - from[0]) / scale, before.end[0][1] + (y + 25 - from[1]) / scale];
  assert.ok(Math.hypot(moved[0] - expected[0], moved[1] - expected[1]) < 1.5 / scale, `dragged to ${moved}, expected about ${expected}`);
  assert.deepEqual(JSON.parse(dragged.piece).end.slice(1), before.end.slice(1), 'nobody else moved');
  // WebKit's link in Chromium: the same piece, the same frames.
  assert.match(dragged.link, /^#c=/);
  const chromium = await inChromium(session.url + dragged.link);
  assert.equal(chromium.piece, dragged.piece);
  assert.equal(chromium.frames, dragged.frames, 'the edited piece’s frames, bit for bit');
  // And Chromium's link of that piece back in WebKit.
  await openWebKit(session.url + chromium.link);
  const back = await pieceAndFrames();
  assert.equal(back.piece, dragged.piece);
  assert.equal(back.frames, dragged.frames);
});
