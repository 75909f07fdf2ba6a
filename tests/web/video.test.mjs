// SPDX-License-Identifier: MIT
// The video export: clicking "Video (WebM)" plays the piece once while recording, shows that it
// records, and saves <piece>.webm; decoded, the video lasts the piece's length (counts * 60 / tempo)
// and shows the dancers where the playback has them; with music loaded the video carries it. Stopping
// the recording saves nothing and keeps the piece.
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { after, before, test } from 'node:test';

import { launch, openFile, runApp, settle, state, statusText, toScreen } from './harness.mjs';
import { wav } from './wav.mjs';

let session;
before(async () => {
  session = await launch();
});
after(() => session.close());

// 8 counts at 120 bpm: 4 s. Ana walks from (100, 200) to (500, 200) in a straight line at constant
// speed, so at 2 s she is at (300, 200); Bo stands at (300, 350).
const PIECE = {
  start: [[100, 200], [300, 350]],
  end: [[500, 200], [300, 350]],
  dancers: [{ name: 'Ana', color: '#dd3333' }, { name: 'Bo', color: '#3333dd' }],
  settings: { motion: 'linear' },
  stage: { width: 12, depth: 8, unit: 'm', audience: 'bottom', scale: 50, corner: [0, 0] },
  timing: { tempo: 120, counts: 8 },
};
const SECONDS = (8 * 60) / 120;

// The recording starts with the first frame of playback and stops two animation frames after its
// last, and MediaRecorder stamps frames with the capture clock: the video's length is the piece's
// to a few frames. On this loaded two-core machine a frame can come 100 ms late, so 0.25 s: half a
// count at 120 bpm, well under the count a wrong tempo or a missed stop would add or take away.
const TOLERANCE_SECONDS = 0.25;

// Records the piece shown with the button, as a user does; resolves to the video's bytes and name.
async function recordVideo(page) {
  const downloaded = page.waitForEvent('download', { timeout: 60000 });
  await page.click('#export-video');
  assert.equal(await page.textContent('#export-video'), 'Stop recording');
  assert.match(await statusText(page), /^Recording… the piece plays once \(4\.0 s\)/);
  const download = await downloaded;
  assert.equal(await page.textContent('#export-video'), 'Video (WebM)');
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

// The video decoded in a blank page of its own (the app's Content-Security-Policy plays no media
// from blob: addresses): its length, its size, and the colours of row `row` of the frame at
// `seconds`. A MediaRecorder WebM carries no length: it is known once the end is sought.
async function decodeVideo(context, bytes, seconds, row) {
  const viewer = await context.newPage();
  try {
    return await viewer.evaluate(
      async ({ base64, at, y }) => {
        const data = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const video = document.createElement('video');
        video.muted = true;
        video.src = URL.createObjectURL(new Blob([data], { type: 'video/webm' }));
        const once = (name) => new Promise((resolve, reject) => {
          video.addEventListener(name, resolve, { once: true });
          video.addEventListener('error', () => reject(new Error(`the video does not decode: ${video.error?.message}`)), { once: true });
        });
        await once('loadedmetadata');
        if (!Number.isFinite(video.duration)) {
          const known = new Promise((resolve) => {
            const look = () => {
              if (Number.isFinite(video.duration)) resolve();
            };
            video.addEventListener('durationchange', look);
            video.addEventListener('timeupdate', look);
          });
          video.currentTime = 1e9;
          await known;
        }
        const duration = video.duration;
        video.currentTime = at;
        await once('seeked');
        const canvas = new OffscreenCanvas(video.videoWidth, video.videoHeight);
        const g = canvas.getContext('2d');
        g.drawImage(video, 0, 0);
        const pixels = g.getImageData(0, Math.round(y), video.videoWidth, 1).data;
        const colours = Array.from({ length: video.videoWidth }, (_, x) => Array.from(pixels.slice(4 * x, 4 * x + 3)));
        return { duration, width: video.videoWidth, height: video.videoHeight, colours };
      },
      { base64: bytes.toString('base64'), at: seconds, y: row },
    );
  } finally {
    await viewer.close();
  }
}

// A stage point as a pixel of the stage canvas (device pixels), shifted by `offset` CSS pixels.
async function canvasPixel(page, point, [dx, dy] = [0, 0]) {
  const [x, y] = await toScreen(page, point);
  return page.evaluate(([px, py]) => {
    const canvas = document.getElementById('stage');
    const box = canvas.getBoundingClientRect();
    const ratio = canvas.width / box.width;
    return [(px - box.left) * ratio, (py - box.top) * ratio];
  }, [x + dx, y + dy]);
}

const reddish = ([r, g, b]) => r > 150 && g < 120 && b < 120;

test('Video (WebM): the piece played once, its length in seconds, the dancers where playback has them', () =>
  runApp(session, {}, async ({ page, context }) => {
    await openFile(page, PIECE, 'walk.json');
    const markRadius = await page.evaluate(async () => (await import('./stage/hit-test.js')).markRadius(window.sambaApp.view().scale));
    // Below the label at the figure's centre, inside its disc (harness.mjs's FILL_OFFSETS).
    const below = [0, markRadius / 2 + 1.5];
    const canvasSize = await page.evaluate(() => [document.getElementById('stage').width, document.getElementById('stage').height]);
    const onCanvas = [await canvasPixel(page, [100, 200], below), await canvasPixel(page, [500, 200], below)];
    const before = await state(page);

    const video = await recordVideo(page);
    assert.equal(video.name, 'walk.webm');
    assert.equal(video.bytes.subarray(0, 4).toString('hex'), '1a45dfa3', 'an EBML (WebM) file');
    assert.match(await statusText(page), /Saved the playback as a WebM video \(4\.0 s\)/);
    // The video is the stage as drawn, scaled down to at most 640 x 480 pixels' worth.
    const scale = Math.min(1, Math.sqrt((640 * 480) / (canvasSize[0] * canvasSize[1])));
    const [from, to] = onCanvas.map(([x, y]) => [x * scale, y * scale]);
    const decoded = await decodeVideo(context, video.bytes, SECONDS / 2, from[1]);
    assert.ok(decoded.width * decoded.height <= 640 * 480, `${decoded.width} x ${decoded.height}`);
    assert.ok(Math.abs(decoded.width - canvasSize[0] * scale) <= 2 && Math.abs(decoded.height - canvasSize[1] * scale) <= 2, `${decoded.width} x ${decoded.height} from ${canvasSize}`);
    assert.ok(Math.abs(decoded.duration - SECONDS) <= TOLERANCE_SECONDS, `the video lasts ${decoded.duration} s, the piece ${SECONDS} s`);
    // Ana's figure (a disc in her colour) in the frame at 2 s, looked for along the middle of her walk
    // (away from her start and end marks), where playback has her then: halfway, to the
    // tolerance's worth of her walk.
    const walk = to[0] - from[0];
    const disc = decoded.colours.flatMap((colour, x) => (reddish(colour) && x > from[0] + 0.2 * walk && x < from[0] + 0.8 * walk ? [x] : []));
    assert.ok(disc.length > 0, 'Ana is drawn');
    assert.ok(disc.at(-1) - disc[0] < 0.1 * walk, `one figure: ${disc[0]} to ${disc.at(-1)}`);
    const along = ((disc[0] + disc.at(-1)) / 2 - from[0]) / walk;
    assert.ok(Math.abs(along - 0.5) <= TOLERANCE_SECONDS / SECONDS, `Ana at ${along} of her walk at 2 s`);
    assert.deepEqual(await state(page), before, 'recording changes nothing in the piece');
  }));

test('Video (WebM) with music loaded carries the music; Stop recording saves nothing', () =>
  runApp(session, {}, async ({ page, context }) => {
    await openFile(page, PIECE, 'walk.json');
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#load-audio')]);
    await chooser.setFiles({ name: 'tone.wav', mimeType: 'audio/wav', buffer: wav(6) });
    await page.waitForFunction(() => /Loaded the music/.test(document.getElementById('status').textContent));

    const video = await recordVideo(page);
    assert.match(await statusText(page), /Saved the playback as a WebM video \(4\.0 s, with the music\)/);
    // The sound track decoded on its own: about 4 s of the 440 Hz tone (amplitude 12000 / 32768).
    const viewer = await context.newPage();
    const sound = await viewer.evaluate(async (base64) => {
      const data = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const audio = await new OfflineAudioContext(1, 1, 48000).decodeAudioData(data.buffer);
      const samples = audio.getChannelData(0);
      let peak = 0;
      for (const sample of samples) peak = Math.max(peak, Math.abs(sample));
      return { duration: audio.duration, peak };
    }, video.bytes.toString('base64'));
    await viewer.close();
    assert.ok(Math.abs(sound.duration - SECONDS) <= TOLERANCE_SECONDS, `the music in the video lasts ${sound.duration} s`);
    assert.ok(sound.peak > 0.2 && sound.peak < 0.6, `the tone is heard: peak ${sound.peak}`);

    let saved = 0;
    page.on('download', () => ++saved);
    await page.click('#export-video');
    await page.waitForTimeout(1000);
    assert.ok((await page.evaluate(() => window.sambaApp.selection())).playing, 'playing while recording');
    await page.click('#export-video');
    assert.equal(await statusText(page), 'Recording stopped: no video was saved.');
    assert.equal(await page.textContent('#export-video'), 'Video (WebM)');
    assert.equal((await page.evaluate(() => window.sambaApp.selection())).playing, false);
    await page.waitForTimeout(500);
    await settle(page);
    assert.equal(saved, 0, 'no download');
  }));
