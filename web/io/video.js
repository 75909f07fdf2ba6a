// SPDX-License-Identifier: MIT
// video.js: the playback as a WebM video. The stage's drawings (copied onto a canvas whose
// captureStream gives the frames) and, when music is loaded, the music as it plays (audio.js) are
// recorded with MediaRecorder while the piece plays once from the start, in real time at its tempo;
// the video is saved as <piece>.webm. While it records the button reads "Stop recording": pressing
// it, or pausing, stops and saves nothing.
import { durationSeconds, secondsLabel, timingOf } from '../piece/timing.js';
import { baseNameFor, downloadBlob } from './files.js';

const FRAMES_PER_SECOND = 30;
const VIDEO_BITS_PER_SECOND = 2500000;
// A recording is held in memory until it is saved: at the bit rate above, 15 minutes is about 280 MB.
export const MOST_VIDEO_SECONDS = 15 * 60;
const TYPES = ['video/webm;codecs=vp9,opus', 'video/webm;codecs=vp8,opus', 'video/webm'];
// Frames are encoded as they come. On a busy two-core machine, of the 120 frames of a 4 s piece at
// 880 x 608 pixels VP8 kept 10 to 30 and lost the end, VP9 about 95 with gaps up to 0.7 s; at
// 640 x 442 both kept over 110, evenly. The stage is scaled down to at most this many pixels (even
// sides, as video players want).
const MOST_FRAME_PIXELS = 640 * 480;
const BUTTON_TEXT = 'Video (WebM)';

function copyStage(frame, canvas) {
  const scale = Math.min(1, Math.sqrt(MOST_FRAME_PIXELS / (canvas.width * canvas.height)));
  const [width, height] = [canvas.width, canvas.height].map((side) => 2 * Math.max(1, Math.round((side * scale) / 2)));
  if (frame.width !== width || frame.height !== height) [frame.width, frame.height] = [width, height];
  const g = frame.getContext('2d');
  g.fillStyle = getComputedStyle(document.body).backgroundColor;
  g.fillRect(0, 0, width, height);
  g.drawImage(canvas, 0, 0, width, height);
}

export function attachVideo(elements, editor, stage, audio) {
  const { exportVideo: button } = elements;
  let recording = null; // {recorder, chunks, name, seconds, save}: the video being recorded
  let capturing = null; // the canvas the stage's drawings are copied onto, until its recorder stops

  function show() {
    button.textContent = recording ? 'Stop recording' : BUTTON_TEXT;
    button.classList.toggle('recording', recording !== null);
    button.setAttribute('aria-pressed', String(recording !== null));
  }

  function start() {
    if (!stage.usableResult) {
      editor.warn('The paths are still being computed: try again in a moment.');
      return;
    }
    const seconds = durationSeconds(timingOf(editor.choreography));
    if (seconds > MOST_VIDEO_SECONDS) {
      editor.warn(`The piece lasts ${secondsLabel(seconds)}: a video can be at most ${MOST_VIDEO_SECONDS / 60} minutes long.`);
      return;
    }
    const type = typeof MediaRecorder === 'undefined' ? undefined : TYPES.find((entry) => MediaRecorder.isTypeSupported(entry));
    if (!type || typeof stage.canvas.captureStream !== 'function') {
      editor.warn('This browser cannot record a WebM video: try Chromium or Firefox.');
      return;
    }
    editor.setTime(0);
    const frame = document.createElement('canvas');
    copyStage(frame, stage.canvas);
    const stream = frame.captureStream(FRAMES_PER_SECOND);
    const music = audio.recordingTrack();
    if (music) stream.addTrack(music);
    const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: VIDEO_BITS_PER_SECOND });
    const ended = { recorder, chunks: [], name: `${baseNameFor(editor.choreography.title)}.webm`, seconds, save: false };
    recording = ended;
    capturing = frame;
    recorder.addEventListener('dataavailable', (event) => {
      if (event.data.size > 0) ended.chunks.push(event.data);
    });
    recorder.addEventListener('error', () => {
      if (recording === ended) {
        recording = null;
        show();
        editor.pause();
      }
      editor.warn('The video could not be recorded: nothing was saved.');
    });
    recorder.addEventListener('stop', () => {
      stream.getVideoTracks().forEach((track) => track.stop());
      if (capturing === frame) capturing = null;
      if (!ended.save) return;
      downloadBlob(new Blob(ended.chunks, { type: 'video/webm' }), ended.name);
      editor.say(`Saved the playback as a WebM video (${secondsLabel(ended.seconds)}${music ? ', with the music' : ''}).`);
    });
    // Together: the recorder's 'start' event comes half a second later, and with music not before
    // the music plays.
    recorder.start(1000);
    editor.play();
    show();
    editor.say(`Recording… the piece plays once (${secondsLabel(seconds)}); Stop recording ends it without saving.`);
  }

  // Ends the recording; `save` keeps the video (the piece played to its end).
  function stop(save) {
    if (!recording) return;
    const ended = recording;
    recording = null;
    ended.save = save;
    if (!save) {
      editor.pause();
      if (ended.recorder.state !== 'inactive') ended.recorder.stop();
      editor.say('Recording stopped: no video was saved.');
    } else {
      // The last frame (the end formation) is drawn after playback stops: it is taken once painted.
      requestAnimationFrame(() => requestAnimationFrame(() => ended.recorder.stop()));
    }
    show();
  }

  // Each drawing of the stage is copied, scaled down, onto the page's background (the stage canvas
  // is transparent around the floor, which a video would show black).
  stage.afterDraw.push(() => {
    if (capturing) copyStage(capturing, stage.canvas);
  });

  editor.listen((changes) => {
    if (!recording) return;
    if (changes.opened) stop(false);
    else if (changes.playing && !editor.playing) stop(editor.time >= 1);
  });
  button.addEventListener('click', () => (recording ? stop(false) : start()));
  show();
}
