// SPDX-License-Identifier: MIT
// The page under a hostile link or file: the Content-Security-Policy (no inline script, no eval,
// nothing from another origin) is sent by the server and carried by the page; names and file names
// carrying markup and script are shown as text, run nothing and break no policy; share links are
// made and read the same where the browser lacks Uint8Array's base64 methods.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { CONTENT_SECURITY_POLICY, PAGE_POLICY } from '../../build-scripts/serve.mjs';
import { fragmentOf, textOfFragment } from './fragments.mjs';
import { launch, mouseDrag, nameField, openApp, openFile, settle, state, statusText } from './harness.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// Every Content-Security-Policy violation of the page, from its first script on.
function countViolations() {
  window.policyViolations = [];
  document.addEventListener('securitypolicyviolation', (event) => window.policyViolations.push(`${event.violatedDirective} ${event.blockedURI}`));
}
const violations = (page) => page.evaluate(() => window.policyViolations);

// Names that a careless page would run or render as markup (each at most 100 characters, as the
// roster allows).
const HOSTILE_NAMES = [
  '<img src=x onerror="window.ranScript = 1">',
  '<script>window.ranScript = 2</script>',
  '"><svg onload="window.ranScript = 3"></svg>',
  "javascript:window.ranScript = 4//<b>bold</b>",
  '<style>body { display: none }</style>&amp;',
];
const hostilePiece = {
  start: HOSTILE_NAMES.map((_, i) => [100 + 120 * i, 300]),
  end: HOSTILE_NAMES.map((_, i) => [100 + 120 * i, 100 + 40 * i]),
  dancers: HOSTILE_NAMES.map((name) => ({ name })),
};

// The elements the page's own markup and code make: a name that became markup would add to them.
const elementCounts = (page) =>
  page.evaluate(() => Object.fromEntries(['img', 'script', 'svg', 'style', 'b', 'iframe'].map((tag) => [tag, document.getElementsByTagName(tag).length])));

test('the server sends the policy and the page carries it in a meta tag', async () => {
  const response = await fetch(session.url);
  assert.equal(response.headers.get('content-security-policy'), CONTENT_SECURITY_POLICY);
  const html = await response.text();
  const meta = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)">/);
  assert.ok(meta, 'a meta tag for static hosts');
  assert.equal(meta[1], PAGE_POLICY);
  assert.doesNotMatch(html, /<script(?![^>]*\bsrc=)[^>]*>|\son[a-z]+=|\sstyle=/i, 'no inline script, handler or style in the page');
  assert.doesNotMatch(CONTENT_SECURITY_POLICY, /'unsafe-(eval|inline)'|https?:|\*/);
});

test('the policy holds: inline script, inline handlers and other origins are refused, and each refusal is counted', () =>
  withPage(async ({ page, problems }) => {
    assert.deepEqual(await violations(page), [], "the page's own start breaks no policy");
    await page.evaluate(() => {
      const script = document.createElement('script');
      script.textContent = 'window.ranScript = "inline"';
      document.body.append(script);
      const foreign = document.createElement('script');
      foreign.src = 'https://scripts.invalid/x.js';
      document.body.append(foreign);
      const button = document.createElement('button');
      button.setAttribute('onclick', 'window.ranScript = "handler"');
      document.body.append(button);
      button.click();
    });
    // Each refusal is reported by both policies, the header's and the meta tag's.
    await page.waitForFunction(() => window.policyViolations?.length >= 6);
    assert.equal(await page.evaluate(() => window.ranScript), undefined);
    const directives = (await violations(page)).map((entry) => entry.split(' ')[0]).sort();
    assert.deepEqual(directives, ['script-src-attr', 'script-src-attr', 'script-src-elem', 'script-src-elem', 'script-src-elem', 'script-src-elem']);
    // The module's glue makes no function from text: eval stays refused and the solver works.
    assert.equal(await page.evaluate(async () => (await import('./solver/samba.js')).createSolver().then((solver) => solver.solve({ start: [[0, 0]], end: [[1, 1]] }).frames.length)), 32);
    // The browser tells the console of each refusal, and of nothing else.
    assert.equal(problems.length, 6);
    for (const problem of problems) assert.match(problem, /violates the following Content Security Policy directive/);
  }));

// Runs body on a fresh page of the app whose policy violations are counted.
async function withPage(body, options = {}) {
  const app = await openApp(session, { initScript: countViolations, ...options });
  try {
    await body(app);
  } finally {
    await app.context.close();
  }
}

test('a link whose names carry markup and script shows them as text and runs nothing', async () => {
  const app = await openApp(session, { fragment: fragmentOf(JSON.stringify(hostilePiece)), initScript: countViolations });
  const { page } = app;
  try {
    const before = await elementCounts(page);
    assert.deepEqual((await state(page)).dancers.map(({ name }) => name), HOSTILE_NAMES);
    for (let i = 0; i < HOSTILE_NAMES.length; ++i) assert.equal(await nameField(page, i).inputValue(), HOSTILE_NAMES[i]);
    // The names drawn on the stage and told in the status line, as the text they are.
    // (a long name is drawn shortened, with an ellipsis).
    const drawnNames = await page.evaluate(() => window.sambaApp.drawnNames());
    assert.ok(drawnNames.length >= 3);
    for (const { dancer, text } of drawnNames) assert.ok(HOSTILE_NAMES[dancer].startsWith(text.replace(/…$/, '')), `drawn: ${text}`);
    await page.focus('#stage');
    await page.keyboard.press('n');
    assert.ok((await statusText(page)).startsWith(`${HOSTILE_NAMES[0]} (1 of 5)`), await statusText(page));
    const cells = await page.locator('#places tbody').textContent();
    for (const name of HOSTILE_NAMES) assert.ok(cells.includes(name), `listed: ${name}`);
    // A name typed into the roster is text too.
    await nameField(page, 1).fill('<img src=y onerror="window.ranScript = 5">');
    await nameField(page, 1).press('Enter');
    await settle(page);
    assert.deepEqual(await elementCounts(page), before);
    assert.equal(await page.evaluate(() => window.ranScript), undefined);
    assert.ok(await page.locator('#stage').isVisible(), 'no style from a name applies');
    assert.deepEqual(await violations(page), []);
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
});

test('a file whose name and dancers carry markup opens as text', async () => {
  const app = await openApp(session, { initScript: countViolations });
  const { page } = app;
  try {
    const before = await elementCounts(page);
    const fileName = '<img src=z onerror="window.ranScript=6">.json';
    await openFile(page, hostilePiece, fileName);
    assert.ok((await statusText(page)).includes(`Opened ${fileName}.`));
    assert.equal(await page.inputValue('#title'), '<img src=z onerror="window.ranScript=6">', 'the title, from the file name, as text');
    assert.deepEqual((await state(page)).dancers.map(({ name }) => name), HOSTILE_NAMES);
    assert.deepEqual(await elementCounts(page), before);
    assert.equal(await page.evaluate(() => window.ranScript), undefined);
    assert.deepEqual(await violations(page), []);
    assert.deepEqual(app.problems, []);
  } finally {
    await app.context.close();
  }
});

// Removes Uint8Array's base64 methods, as in a browser that has none.
function withoutNativeBase64() {
  delete Uint8Array.prototype.toBase64;
  delete Uint8Array.fromBase64;
}

test('without Uint8Array base64 methods a link is written and read back the same', async () => {
  const bare = await openApp(session, { initScript: withoutNativeBase64 });
  let fragment;
  let edited;
  try {
    const { page } = bare;
    assert.equal(await page.evaluate(() => typeof Uint8Array.fromBase64), 'undefined');
    const first = await state(page);
    await mouseDrag(page, first.end[1], [first.end[1][0] + 21.7, first.end[1][1] - 13.1]);
    await nameField(page, 0).fill('Ana “the first” ✓');
    await nameField(page, 0).press('Enter');
    await settle(page);
    edited = await state(page);
    fragment = await page.evaluate(() => location.hash);
    assert.match(fragment, /^#c=[A-Za-z0-9_-]+$/);
    // The same text as the browser's own methods and Node's base64url give.
    assert.deepEqual(JSON.parse(textOfFragment(fragment)), edited);
    assert.equal(await page.evaluate(async () => (await import('./io/share.js')).encodeFragment(window.sambaApp.state())), fragment);
    assert.deepEqual(bare.problems, []);
  } finally {
    await bare.context.close();
  }
  // Read back without the methods, and with them.
  for (const initScript of [withoutNativeBase64, undefined]) {
    const app = await openApp(session, { fragment, initScript });
    try {
      assert.equal(JSON.stringify(await state(app.page)), JSON.stringify(edited));
      assert.deepEqual(app.problems, []);
    } finally {
      await app.context.close();
    }
  }
  // A damaged link is still called damaged, not an unexpected failure.
  const damaged = await openApp(session, { fragment: '#c=<<not base64>>', initScript: withoutNativeBase64 });
  try {
    assert.match(await statusText(damaged.page), /This link cannot be opened: the link is damaged: it is not base64url text/);
  } finally {
    await damaged.context.close();
  }
});
