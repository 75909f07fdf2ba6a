// SPDX-License-Identifier: MIT
// Music: a file is loaded with the button, decoded, its waveform drawn under the timeline; playing,
// the count shown matches the audio clock to 20 ms, with the offset of count 1; the file keeps the
// music's name and offset, not the music; a file that is not audio gives a message and keeps the piece.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp, settle, state, statusText } from './harness.mjs';
import { wav } from './wav.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

const PIECE = { start: [[100, 100], [300, 100]], end: [[100, 300], [300, 300]], timing: { tempo: 120, counts: 8 } };

test('loaded music plays in sync: the count shown is the count of the audio clock, to 20 ms', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'duet.json');
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#load-audio')]);
    await chooser.setFiles({ name: 'tone.wav', mimeType: 'audio/wav', buffer: wav(6) });
    await page.waitForFunction(() => /Loaded the music/.test(document.getElementById('status').textContent));
    assert.match(await statusText(page), /Loaded the music “tone\.wav” \(6\.0 s\)/);
    assert.equal(await page.textContent('#audio-name'), 'tone.wav');
    assert.equal(await page.locator('#waveform').isVisible(), true);
    const inked = await page.evaluate(() => {
      const canvas = document.getElementById('waveform');
      const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      let count = 0;
      for (let k = 3; k < data.length; k += 4) if (data[k] > 0) ++count;
      return count / (canvas.width * canvas.height);
    });
    assert.ok(inked > 0.3, `the tone's waveform fills the strip (${inked})`);

    // Count 1 half a second into the music.
    await page.click('#audio-offset');
    await page.fill('#audio-offset', '0.5');
    await page.keyboard.press('Tab');
    await settle(page);
    assert.deepEqual((await state(page)).timing, { tempo: 120, counts: 8, offset: 0.5, audio: 'tone.wav' });

    await page.click('#play');
    const gaps = [];
    for (let k = 0; k < 10; ++k) {
      await page.waitForTimeout(250);
      // Right after a drawing: the time drawn against the audio clock, in seconds.
      const gap = await page.evaluate(
        () =>
          new Promise((resolve) =>
            requestAnimationFrame(() => {
              const { time, playing } = window.sambaApp.selection();
              const position = window.sambaApp.audioPosition();
              resolve(playing && position !== null ? 0.5 + time * 4 - position : null);
            }),
          ),
      );
      if (gap !== null) gaps.push(gap);
    }
    assert.ok(gaps.length >= 5, `measured while playing: ${gaps}`);
    for (const gap of gaps) assert.ok(Math.abs(gap) <= 0.02, `the count shown is ${gap * 1000} ms from the music's`);
  }));

test('a file that is not music gives a message and the piece is kept', () =>
  runApp(session, {}, async ({ page }) => {
    await openFile(page, PIECE, 'duet.json');
    const before = await state(page);
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#load-audio')]);
    await chooser.setFiles({ name: 'notes.wav', mimeType: 'audio/wav', buffer: Buffer.from('these are not sounds') });
    await page.waitForFunction(() => /cannot be decoded/.test(document.getElementById('status').textContent));
    assert.equal(await statusText(page), 'This audio file cannot be decoded: it is not music this browser can play. Your piece is unchanged.');
    assert.deepEqual(await state(page), before);
    assert.equal(await page.locator('#waveform').isVisible(), false);
    assert.equal(await page.textContent('#audio-name'), 'No music');
  }));
