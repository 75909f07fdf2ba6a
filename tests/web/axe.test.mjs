// SPDX-License-Identifier: MIT
// axe.test.mjs: an accessibility scan (axe-core) of the page with a piece open and its warnings
// listed, then with each dialog open: no serious or critical violation. (Finding 11: the roster's
// list held items that were not list items, and two landmarks were both called "Stage".)
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp, settle } from './harness.mjs';

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// Dancers who pass close to each other and one who leaves the stage: warnings of every kind.
const CROSSING = {
  title: 'Crossing',
  start: [[100, 100], [500, 110], [300, 300], [200, 200]],
  end: [[500, 100], [100, 110], [300, 300], [650, 200]],
  dancers: [{ name: 'Ana' }, { name: 'Ben' }, { name: 'Cleo' }, { name: 'Dee' }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
};

// The serious and critical violations of a scan of the page as it is, as "rule: target" lines.
async function violations(page) {
  const found = await page.evaluate(async () => {
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return result.violations.map(({ id, impact, nodes }) => ({ id, impact, targets: nodes.map((node) => node.target.join(' ')) }));
  });
  return found.filter(({ impact }) => impact === 'serious' || impact === 'critical').flatMap(({ id, targets }) => targets.map((target) => `${id}: ${target}`));
}

test('axe finds no serious or critical violation with a piece open, its warnings listed, and each dialog open', () =>
  runApp(session, { contextOptions: { bypassCSP: true } }, async ({ page }) => {
    await openFile(page, CROSSING, 'crossing.json');
    assert.ok((await page.locator('#warning-list .warning').count()) >= 2, 'warnings are listed');
    await page.addScriptTag({ path: AXE });
    assert.deepEqual(await violations(page), [], 'the page');
    // Every landmark has a name of its own.
    const landmarks = await page.evaluate(() =>
      [...document.querySelectorAll('main, header, aside, section[aria-label], section[aria-labelledby]')].map(
        (element) => element.getAttribute('aria-label') ?? document.getElementById(element.getAttribute('aria-labelledby') ?? '')?.textContent ?? element.tagName,
      ),
    );
    assert.equal(new Set(landmarks).size, landmarks.length, `landmarks named apart: ${landmarks}`);
    for (const opener of ['#new', '#library', '#keys']) {
      await page.click(opener);
      assert.equal(await page.locator('dialog[open]').count(), 1);
      assert.deepEqual(await violations(page), [], `with ${opener}'s dialog open`);
      await page.keyboard.press('Escape');
      await settle(page);
    }
  }));
