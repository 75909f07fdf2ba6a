// SPDX-License-Identifier: MIT
// playback.js: plays the piece. While the editor is playing, every drawing of the stage first moves
// the time on by the time passed since the previous drawing; the whole piece lasts duration()
// milliseconds (its counts at its tempo, timing.js; PLAY_MILLISECONDS unless told) and playback
// stops at the end.
export const PLAY_MILLISECONDS = 4000;

export function attachPlayback(stage, editor, button, duration = () => PLAY_MILLISECONDS) {
  let clock = null; // the animation frame time of the previous step, null before the first
  editor.listen(({ playing }) => {
    if (!playing) return;
    button.textContent = editor.playing ? 'Pause' : 'Play';
    clock = null;
    if (editor.playing) stage.requestDraw();
  });
  stage.beforeDraw.push((now) => {
    if (!editor.playing) return;
    if (clock === null) {
      clock = now;
      stage.requestDraw();
      return;
    }
    const next = editor.time + (now - clock) / duration();
    clock = now;
    editor.setTime(Math.min(next, 1), { playback: true });
    if (next >= 1) editor.pause();
    else stage.requestDraw();
  });
  button.addEventListener('click', () => editor.togglePlay());
}
