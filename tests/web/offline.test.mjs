// SPDX-License-Identifier: MIT
// The packaged page (build-scripts/package.sh, dist/) served by a plain static server (Python's
// http.server: no policy header, its own MIME types) works, then works offline after its first
// visit: the network cut and the server stopped, it opens, computes, and opens a share link.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { after, before, test } from 'node:test';

import { fragmentOf } from './fragments.mjs';
import { launch, mouseDrag, settle, state } from './harness.mjs';

const DIST = fileURLToPath(new URL('../../dist/', import.meta.url));

let session;
let server;
let url;
before(async () => {
  assert.ok(existsSync(`${DIST}files.json`), 'dist/ is written by build-scripts/package.sh (test.sh runs it first)');
  session = await launch();
  server = spawn('python3', ['-u', '-m', 'http.server', '0', '--bind', '127.0.0.1', '--directory', DIST], { stdio: ['ignore', 'pipe', 'pipe'] });
  url = await new Promise((resolve, reject) => {
    server.stdout.on('data', (chunk) => {
      const port = String(chunk).match(/port (\d+)/);
      if (port) resolve(`http://127.0.0.1:${port[1]}/`);
    });
    server.once('exit', (code) => reject(new Error(`the static server stopped (${code})`)));
  });
});
after(async () => {
  if (server.exitCode === null) server.kill();
  await session.close();
});

function countViolations() {
  window.policyViolations = [];
  document.addEventListener('securitypolicyviolation', (event) => window.policyViolations.push(event.violatedDirective));
}

test('dist/ served by a plain static server works, and offline after the first visit', async () => {
  const context = await session.browser.newContext({ viewport: { width: 1200, height: 800 } });
  const problems = [];
  try {
    const page = await context.newPage();
    page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
    });
    await page.addInitScript(countViolations);
    await page.goto(url);
    await settle(page);
    const online = await state(page);
    assert.ok(online.start.length > 0);
    await page.evaluate(() => window.sambaApp.offlineReady);
    assert.equal(await page.evaluate(() => JSON.stringify(window.policyViolations)), '[]');

    // The network cut and the server gone.
    server.kill();
    await new Promise((resolve) => server.once('exit', resolve));
    await context.setOffline(true);
    await page.reload();
    await settle(page);
    assert.deepEqual((await state(page)).start, online.start);
    const end = (await state(page)).end[0];
    await mouseDrag(page, end, [end[0] + 30, end[1] - 20]);
    const drawn = await page.evaluate(() => window.sambaApp.result());
    assert.deepEqual(drawn.frames.at(-1), (await state(page)).end, 'an edit is computed offline');
    // A share link opened offline.
    const piece = { start: [[100, 100], [300, 100], [500, 100]], end: [[300, 300], [400, 200], [200, 200]] };
    await page.goto(url + fragmentOf(JSON.stringify(piece)));
    await settle(page);
    assert.deepEqual((await state(page)).start, piece.start);
    assert.equal((await page.evaluate(() => window.sambaApp.result())).frames.length, 32);
    assert.equal(await page.evaluate(() => JSON.stringify(window.policyViolations)), '[]');
    assert.deepEqual(problems, []);
  } finally {
    await context.close();
  }
});

test('the manifest makes the page installable: a name, a start page in dist/, an icon', async () => {
  const manifest = JSON.parse(await (await import('node:fs/promises')).readFile(`${DIST}manifest.webmanifest`, 'utf8'));
  assert.equal(manifest.name, 'SAMBA Studio');
  assert.equal(manifest.start_url, './');
  assert.equal(manifest.display, 'standalone');
  for (const icon of manifest.icons) assert.ok(existsSync(`${DIST}${icon.src}`), icon.src);
});
