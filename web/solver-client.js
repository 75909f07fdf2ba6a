// solver-client.js: the page's side of the solver worker. Every edit calls request(); while the
// worker is busy only the newest request waits (older waiting ones are superseded), so a fast drag
// never builds a queue. Each answer says whether it belongs to the newest request (`current`); an
// answer to a superseded request is still passed on so a drag shows progress, and the caller
// decides what to draw.

const startWorker = () => new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });

export class SolverClient {
  // `createWorker` makes the worker (something with postMessage, onmessage and onerror): the
  // solver's worker.js unless another is given.
  constructor(onAnswer, createWorker = startWorker) {
    this.onAnswer = onAnswer;
    this.worker = createWorker();
    this.worker.onmessage = ({ data }) => this.answered(data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.onAnswer({ id: this.inFlight, ok: false, current: true, message: `the solver worker failed: ${event.message}` });
    };
    this.nextId = 1;
    this.latestId = 0;
    this.inFlight = null;
    this.waiting = null;
  }

  // Returns the request's id. `context` comes back with the answer (e.g. when the edit happened).
  request(choreography, context = {}) {
    const id = this.nextId++;
    this.latestId = id;
    const job = { id, choreography: solverInput(choreography), context };
    if (this.inFlight === null) this.post(job);
    else this.waiting = job;
    return id;
  }

  post(job) {
    this.inFlight = job;
    this.worker.postMessage({ id: job.id, choreography: job.choreography });
  }

  answered(data) {
    const job = this.inFlight;
    this.inFlight = null;
    if (this.waiting) {
      const next = this.waiting;
      this.waiting = null;
      this.post(next);
    }
    if (!job || job.id !== data.id) return;
    this.onAnswer({ ...data, current: data.id === this.latestId, context: job.context });
  }
}

// Only what the solver reads: names, colours and links stay on the page.
function solverInput({ start, end, pins, formations, settings }) {
  return { start, end, pins, formations, settings };
}
