// SPDX-License-Identifier: MIT
// wav.mjs: sound made for the browser tests, so that no audio file is kept in the repository.

// A mono 16-bit PCM WAV of `seconds` of a 440 Hz tone at 22050 Hz, made here.
export function wav(seconds, rate = 22050) {
  const samples = Math.round(seconds * rate);
  const data = Buffer.alloc(44 + 2 * samples);
  data.write('RIFF', 0);
  data.writeUInt32LE(36 + 2 * samples, 4);
  data.write('WAVEfmt ', 8);
  data.writeUInt32LE(16, 16);
  data.writeUInt16LE(1, 20);
  data.writeUInt16LE(1, 22);
  data.writeUInt32LE(rate, 24);
  data.writeUInt32LE(2 * rate, 28);
  data.writeUInt16LE(2, 32);
  data.writeUInt16LE(16, 34);
  data.write('data', 36);
  data.writeUInt32LE(2 * samples, 40);
  for (let k = 0; k < samples; ++k) data.writeInt16LE(Math.round(12000 * Math.sin((2 * Math.PI * 440 * k) / rate)), 44 + 2 * k);
  return data;
}
