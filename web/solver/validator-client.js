// SPDX-License-Identifier: MIT
// validator-client.js: the core's validator, checks and assignment (samba.js's validate, check and
// assign) in a worker of its own, so that reading a large link or file, checking a crowd or
// assigning its places (seconds at thousands of dancers) never blocks the page. validate(text)
// resolves to {choreography, cost}, check(...) to {checks, totals}, assign(...) to {choreography,
// travelBefore, travelAfter}, or they reject with a SambaError saying what is wrong; a worker that
// fails is replaced and its requests refused.
import { SambaError } from './samba.js';

const startWorker = () => new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });

export class ValidatorClient {
  constructor(createWorker = startWorker) {
    this.createWorker = createWorker;
    this.pending = new Map(); // id: {resolve, reject}
    this.nextId = 1;
    this.start();
  }

  start() {
    const worker = this.createWorker();
    worker.onmessage = ({ data: { id, ok, message, ...answer } }) => {
      const request = this.pending.get(id);
      if (!request) return;
      this.pending.delete(id);
      if (ok) request.resolve(answer);
      else request.reject(new SambaError(message));
    };
    worker.onerror = (event) => {
      event.preventDefault?.();
      const failed = [...this.pending.values()];
      this.pending.clear();
      worker.terminate();
      this.start();
      failed.forEach(({ reject }) => reject(new SambaError(`the reader stopped with an error (${event.message || 'no message'})`)));
    };
    this.worker = worker;
  }

  validate(text) {
    if (typeof text !== 'string') return Promise.reject(new SambaError('a choreography must be given as JSON text'));
    return this.ask({ validate: text }).then(({ json, missing, cost }) => {
      const choreography = JSON.parse(json);
      for (const field of missing) delete choreography[field];
      return { choreography, cost };
    });
  }

  // The checks and the separation proof of a result ({frames, times} as solveFlat gives them) of a
  // valid choreography: resolves to {checks, totals}, checks as samba.js's check gives them but
  // with only the first `most` entries of each list, totals: {spacing, speed, acceleration,
  // offStage, forbidding}, how many there are.
  check(choreography, { frames, times }, most) {
    return this.ask({ check: { choreography, frames, times, most } });
  }

  // Who goes where: resolves to samba.js's assign(choreography, kept) answer, {choreography,
  // travelBefore, travelAfter}.
  assign(choreography, kept) {
    return this.ask({ assign: { choreography, kept } });
  }

  ask(request) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, ...request });
    });
  }
}
