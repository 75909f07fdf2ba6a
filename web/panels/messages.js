// SPDX-License-Identifier: MIT
// messages.js: the core's messages (a JSON path and what is wrong: "timing.tempo: must be in [20,
// 400] beats per minute") in the words of the page. A value typed into a control is refused with
// the control's name and range ("Tempo must be 20 to 400 bpm"); a file or a link with what in it is
// wrong, the field's path kept in brackets for whoever edits the file by hand.
import { rules } from '../solver/rules.js';

const number = (x) => x.toLocaleString('en');

// Each field a control sets: the control's name (as its label reads) and the range it takes.
const CONTROLS = {
  title: () => ({ name: 'The title', range: `one line of at most ${rules().limits.maxTitleCharacters} characters` }),
  'timing.tempo': () => ({ name: 'Tempo', range: `${rules().limits.minTempo} to ${rules().limits.maxTempo} bpm` }),
  'timing.counts': () => ({ name: 'Length', range: `1 to ${number(rules().limits.maxCounts)} counts` }),
  'timing.offset': () => ({ name: 'Count 1 at', range: `${number(-rules().limits.maxOffset)} to ${number(rules().limits.maxOffset)} s into the music` }),
  'timing.audio': () => ({ name: 'The music’s name', range: `at most ${rules().limits.maxAudioNameBytes} bytes long` }),
  'limits.spacing': () => ({ name: 'The spacing limit (closer than)', range: `more than 0 and at most ${number(rules().limits.maxSpacing)} m` }),
  'limits.speed': () => ({ name: 'The speed limit (faster than)', range: `more than 0 and at most ${number(rules().limits.maxSpeed)} m/s` }),
  'limits.acceleration': () => ({ name: 'The acceleration limit (accelerating more than)', range: `more than 0 and at most ${number(rules().limits.maxAcceleration)} m/s²` }),
  'settings.frames': () => ({ name: 'Frames between start and end', range: `1 to ${number(rules().limits.maxFrames)}` }),
  'settings.radius': () => ({ name: 'The neighbourhood radius', range: `${rules().limits.minRadius} to ${number(rules().limits.maxRadius)}` }),
  'settings.spread': () => ({ name: 'Starting spread', range: `1 to ${number(rules().limits.maxSpread)}` }),
  'stage.width': () => ({ name: 'The stage’s width', range: `${rules().limits.minStageSize} to ${number(rules().limits.maxStageSize)}` }),
  'stage.depth': () => ({ name: 'The stage’s depth', range: `${rules().limits.minStageSize} to ${number(rules().limits.maxStageSize)}` }),
};

// The field a core message is about and the rest of it: "timing.tempo: must be ..." gives
// ["timing.tempo", "must be ..."].
function split(message) {
  const colon = message.indexOf(': ');
  return colon === -1 ? [null, message] : [message.slice(0, colon), message.slice(colon + 2)];
}

const sentence = (path) => {
  const { name, range } = CONTROLS[path]();
  return `${name} must be ${range}`;
};

// A value typed into a control, refused by the core: "Tempo must be 20 to 400 bpm" (the core's own
// words where the field is not one of a control's).
export function controlMessage(coreMessage) {
  const [path] = split(coreMessage);
  return CONTROLS[path] ? sentence(path) : coreMessage;
}

const ORDINAL_FIELDS = { start: 'start place', end: 'end place' };

// What is wrong in a file or a link, in words, after "This file cannot be opened: ".
export function inWords(coreMessage) {
  const malformed = /^malformed JSON at byte (\d+)/u.exec(coreMessage);
  if (malformed) return `it is not a SAMBA piece: its text is not JSON (the first mistake is at byte ${number(Number(malformed[1]))})`;
  if (/^input is over/u.test(coreMessage)) return `it is larger than ${number(rules().limits.maxInputBytes / 1024 / 1024)} MiB`;
  const unknown = /^(input|[\w.[\]]+): unknown field (".*")$/u.exec(coreMessage);
  if (unknown) return `it has a field ${unknown[2]} that a SAMBA piece does not have${unknown[1] === 'input' ? '' : ` (in ${unknown[1]})`}`;
  if (coreMessage === 'format: must be "samba"') return 'it is not a SAMBA piece (its “format” is not “samba”)';
  const version = /^version: unsupported version (-?\d+)$/u.exec(coreMessage);
  if (version) return `it was written by a later SAMBA Studio (file version ${version[1]}), which this one cannot read`;
  const missing = /^(start|end): missing/u.exec(coreMessage);
  if (missing) return `it has no ${missing[1]} formation (“${missing[1]}” is missing)`;
  const place = /^(start|end)\[(\d+)\](?:\[\d\])?: (.*)$/u.exec(coreMessage);
  if (place) return `dancer ${Number(place[2]) + 1}’s ${ORDINAL_FIELDS[place[1]]} is wrong: ${place[3]} (${coreMessage.slice(0, coreMessage.indexOf(':'))})`;
  const [path, problem] = split(coreMessage);
  if (path === 'title') return `its title ${problem.startsWith('at most') ? `is too long (${problem})` : problem}`;
  if (CONTROLS[path]) {
    const { name, range } = CONTROLS[path]();
    return `its ${name.replace(/^The /u, '').replace(/^./u, (c) => c.toLowerCase())} must be ${range} (${path})`;
  }
  return coreMessage;
}
