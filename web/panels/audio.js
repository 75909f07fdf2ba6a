// SPDX-License-Identifier: MIT
// audio.js: the music of a piece, kept on the user's machine (the file keeps only its name and the
// offset of count 1, timing.audio and timing.offset). A file is read only up to MAX_AUDIO_BYTES and
// decoded with Web Audio; one that cannot be decoded gives a message and changes nothing. Its
// waveform is drawn under the timeline over the time the piece lasts (from the offset), and while
// the piece plays the music plays with it: the time shown follows the audio clock, so the count
// drawn is the count heard. A video being recorded (video.js) is given the music as a track.
import { durationSeconds, timingOf } from '../piece/timing.js';
import { rules } from '../solver/rules.js';
import { SambaError } from '../solver/samba.js';
import { controlMessage, inWords } from './messages.js';
import { setProperty, setText } from './page-writes.js';

export const MAX_AUDIO_BYTES = 64 * 1024 * 1024;
const WAVE_COLOR = '#8a8170';

// Peaks of the samples over `columns` equal slices of [from, to) seconds (silence outside the audio).
export function peaks(samples, sampleRate, from, to, columns) {
  const out = new Float32Array(columns);
  for (let c = 0; c < columns; ++c) {
    const first = Math.max(0, Math.floor((from + ((to - from) * c) / columns) * sampleRate));
    const last = Math.min(samples.length, Math.floor((from + ((to - from) * (c + 1)) / columns) * sampleRate));
    let peak = 0;
    for (let k = first; k < last; ++k) peak = Math.max(peak, Math.abs(samples[k]));
    out[c] = peak;
  }
  return out;
}

export function attachAudio(elements, editor, stage, validator) {
  const { audioFile, loadAudio, audioName, audioOffset, waveform } = elements;
  audioOffset.min = String(-rules().limits.maxOffset);
  audioOffset.max = String(rules().limits.maxOffset);
  let context = null;
  let buffer = null; // the decoded music, or null
  let source = null; // the music playing: {node, contextStart, timeStart}
  let recording = null; // where the music also goes while a video is recorded (video.js), or null

  const offsetOf = () => timingOf(editor.choreography).offset;
  const duration = () => durationSeconds(timingOf(editor.choreography));
  // Seconds into the audio at time t of the piece.
  const audioSecondsAt = (t) => offsetOf() + t * duration();

  function drawWaveform() {
    setProperty(waveform, 'hidden', !buffer);
    if (!buffer) return;
    const { width, height } = waveform.getBoundingClientRect();
    const ratio = window.devicePixelRatio || 1;
    waveform.width = Math.max(1, Math.round(width * ratio));
    waveform.height = Math.max(1, Math.round(height * ratio));
    const g = waveform.getContext('2d');
    g.clearRect(0, 0, waveform.width, waveform.height);
    const columns = waveform.width;
    const heights = peaks(buffer.getChannelData(0), buffer.sampleRate, audioSecondsAt(0), audioSecondsAt(1), columns);
    g.fillStyle = WAVE_COLOR;
    const middle = waveform.height / 2;
    heights.forEach((peak, x) => g.fillRect(x, middle - peak * middle, 1, Math.max(1, 2 * peak * middle)));
  }

  function showTiming() {
    const { audio, offset } = timingOf(editor.choreography);
    setText(audioName, buffer ? audio : audio ? `${audio} (load it to hear it)` : 'No music');
    if (document.activeElement !== audioOffset) audioOffset.value = String(offset);
  }

  function stopMusic() {
    if (!source) return;
    source.node.onended = null;
    source.node.stop();
    source = null;
  }

  function startMusic() {
    if (!buffer || !context) return;
    stopMusic();
    const node = context.createBufferSource();
    node.buffer = buffer;
    node.connect(context.destination);
    if (recording) node.connect(recording);
    const into = audioSecondsAt(editor.time);
    const contextStart = context.currentTime;
    // A time before the music's first second (count 1 placed before the music starts) waits, silent.
    if (into >= 0) node.start(contextStart, into);
    else node.start(contextStart - into, 0);
    source = { node, contextStart, timeStart: editor.time };
  }

  editor.listen((changes) => {
    if (changes.playing) {
      if (editor.playing) startMusic();
      else stopMusic();
    }
    if (changes.choreography) {
      showTiming();
      drawWaveform();
    }
  });
  // The audio clock now. currentTime moves in whole buffers of the audio device (20 ms and more
  // on a busy machine), a step that alone would put the count shown a frame off the music;
  // getOutputTimestamp gives the clock at the output (what is heard) and when, in performance.now()'s
  // time, from which it is carried on to now.
  function audioClock() {
    const stamp = context.getOutputTimestamp?.();
    if (!stamp?.performanceTime) return context.currentTime;
    return stamp.contextTime + Math.max(0, performance.now() - stamp.performanceTime) / 1000;
  }

  // After playback.js moves the time on, the audio clock sets it: the music leads.
  stage.beforeDraw.push(() => {
    if (!editor.playing || !source) return;
    const t = source.timeStart + Math.max(0, audioClock() - source.contextStart) / duration();
    editor.setTime(Math.min(t, 1), { playback: true });
  });
  new ResizeObserver(drawWaveform).observe(waveform);
  showTiming();

  loadAudio.addEventListener('click', () => audioFile.click());
  audioFile.addEventListener('change', async () => {
    const file = audioFile.files?.[0];
    audioFile.value = '';
    if (!file) return;
    if (file.size > MAX_AUDIO_BYTES) {
      editor.warn(`This audio file is larger than ${MAX_AUDIO_BYTES / 1024 / 1024} MiB: it was not loaded. Your piece is unchanged.`);
      return;
    }
    try {
      context ??= new AudioContext();
      const decoded = await context.decodeAudioData(await file.arrayBuffer());
      const next = { ...editor.choreography, timing: { ...timingOf(editor.choreography), audio: file.name.slice(0, 200) } };
      validator.validate(JSON.stringify(next));
      buffer = decoded;
      if (next.timing.audio !== timingOf(editor.choreography).audio) editor.commit(next);
      showTiming();
      drawWaveform();
      editor.say(`Loaded the music “${next.timing.audio}” (${decoded.duration.toFixed(1)} s). It stays on this computer; the piece keeps its name and offset.`);
    } catch (error) {
      if (error instanceof SambaError) editor.warn(`This audio file cannot be used: ${inWords(error.message)}. Your piece is unchanged.`);
      else editor.warn('This audio file cannot be decoded: it is not music this browser can play. Your piece is unchanged.');
    }
  });

  audioOffset.addEventListener('change', () => {
    const before = offsetOf();
    const value = audioOffset.value.trim() === '' ? 'nothing' : Number(audioOffset.value);
    const next = { ...editor.choreography, timing: { ...timingOf(editor.choreography), offset: value } };
    try {
      validator.validate(JSON.stringify(next));
    } catch (error) {
      editor.warn(`${controlMessage(error.message)}: it stays at ${before}.`);
      audioOffset.value = String(before);
      return;
    }
    if (value === before) return;
    editor.commit(next);
    editor.say(`Count 1 is ${value} s into the music.`);
  });

  return {
    // Seconds into the audio now, while the music plays (for tests and measurements), else null.
    position: () => (source ? audioSecondsAt(source.timeStart) + Math.max(0, audioClock() - source.contextStart) : null),
    // The music as a track to record, played into it from the next start on; null without music.
    recordingTrack() {
      if (!buffer) return null;
      recording ??= context.createMediaStreamDestination();
      return recording.stream.getAudioTracks()[0];
    },
  };
}
