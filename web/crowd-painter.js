// crowd-painter.js: the dancers of a large crowd at the time shown, written into pixels in a worker
// (crowd-worker.js) while the piece plays or its time is set: the page's thread only puts the
// pixels on the canvas, and stays free for input. Writing the one-pixel links and square marks of
// 10,000 dancers took the page's thread 14 ms or more a drawing (docs/benchmarks.md); the worker
// writes them with the same code as the page (crowd-figure.js), so the picture is the same.
//
// figure(scene) gives the latest picture painted for the scene's result, dancers, links and view
// ({image (an ImageData), rect, time}), asking the worker for the scene's time when the picture is
// of another (one drawing behind while playing: the stage shows the whole figure at the picture's
// time); or null when none fits yet (a new result, a new view), and the page draws that figure
// itself. onPainted() is called when a picture comes, onFailed(message) once when the worker cannot
// be used (no workers in this browser, or the worker failed): the page then draws every figure
// itself.
import { crowdColors, crowdLinks } from './crowd-figure.js';

// A crowd of this many dancers or more has its figure painted in the worker: the page draws a
// thousand dancers' figure itself at the display's rate (docs/benchmarks.md), where a picture a
// drawing behind would gain nothing.
export const PAINTED_DANCERS = 2000;

const canPaintInBackground = () => typeof Worker === 'function' && typeof ImageData === 'function';

const VIEW_FIELDS = ['scale', 'width', 'height', 'ratio', 'half', 'linkColor'];

export class CrowdPainter {
  constructor({ onPainted, onFailed }) {
    this.onPainted = onPainted;
    this.onFailed = onFailed;
    this.failed = false;
    this.worker = null;
    this.piece = null; // {result, colors, links} sent to the worker
    this.latest = null; // {scene, time, image, rect}
    this.spare = null; // {pixels, written}: the pixels of a picture replaced, for the worker to reuse
    this.inFlight = null; // the paint request the worker is drawing
    this.next = null; // the newest request waiting for it
    this.nextId = 1;
  }

  get waiting() {
    return this.inFlight !== null || this.next !== null;
  }

  start() {
    if (this.worker || this.failed) return !this.failed;
    if (!canPaintInBackground()) {
      this.fail('this browser cannot draw in a worker');
      return false;
    }
    this.worker = new Worker(new URL('./crowd-worker.js', import.meta.url), { type: 'module' });
    this.worker.onmessage = ({ data }) => this.painted(data);
    this.worker.onerror = (event) => {
      event.preventDefault?.();
      this.fail(`its drawing worker stopped with an error (${event.message || 'no message'})`);
    };
    return true;
  }

  fail(reason) {
    this.failed = true;
    this.worker?.terminate();
    this.worker = null;
    this.latest = null;
    this.inFlight = null;
    this.next = null;
    this.onFailed(`The crowd is drawn on the page's own thread, as ${reason}: playback may be slower.`);
  }

  // scene: {result, choreography, time, scale, offset, width, height, ratio, half, linkColor}.
  figure(scene) {
    if (!this.start()) return null;
    const colors = crowdColors(scene.choreography);
    const links = crowdLinks(scene.choreography);
    if (this.piece?.result !== scene.result || this.piece.colors !== colors || this.piece.links !== links) {
      this.piece = { result: scene.result, colors, links };
      const { frames, times, n } = scene.result;
      this.worker.postMessage({ piece: { frames, times: times ?? null, n, colors, links } });
      this.latest = null;
      this.inFlight = null;
      this.next = null;
    }
    const fits = this.latest && sameView(this.latest.scene, scene);
    if (!fits || this.latest.time !== scene.time) this.ask(scene);
    return fits ? this.latest : null;
  }

  ask(scene) {
    const request = { id: this.nextId++, scene, time: scene.time };
    const pending = this.inFlight ?? this.next;
    if (pending && pending.time === scene.time && sameView(pending.scene, scene)) return;
    if (this.inFlight) this.next = request;
    else this.post(request);
  }

  post(request) {
    this.inFlight = request;
    const { time, scene } = request;
    const { scale, offset, width, height, ratio, half, linkColor } = scene;
    const paint = { id: request.id, time, scale, offset: [...offset], width, height, ratio, half, linkColor };
    const reused = this.spare;
    this.spare = null;
    if (reused) this.worker.postMessage({ paint: { ...paint, ...reused } }, [reused.pixels]);
    else this.worker.postMessage({ paint });
  }

  painted({ id, time, pixels, rect }) {
    if (this.inFlight?.id !== id) return;
    const { scene } = this.inFlight;
    if (this.latest) this.spare = { pixels: this.latest.image.data.buffer, written: this.latest.rect };
    this.latest = { scene, time, image: new ImageData(new Uint8ClampedArray(pixels), scene.width, scene.height), rect };
    this.inFlight = null;
    if (this.next) {
      const next = this.next;
      this.next = null;
      this.post(next);
    }
    this.onPainted();
  }

  // For the tests: the worker fails as a real one can.
  forceFault() {
    if (this.start()) this.worker.postMessage({ fault: 'throw' });
  }
}

function sameView(a, b) {
  return VIEW_FIELDS.every((field) => a[field] === b[field]) && a.offset[0] === b.offset[0] && a.offset[1] === b.offset[1];
}
