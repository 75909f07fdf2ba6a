// solver-client.js with a worker stand-in: one request at a time in the worker, only the newest
// waiting request sent next, every answer passed on with whether it is the newest and its context.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { SolverClient } from '../../web/solver-client.js';

class FakeWorker {
  constructor() {
    this.posted = [];
  }

  postMessage(message) {
    this.posted.push(message);
  }

  // The worker answers its oldest unanswered request.
  answer(answered) {
    const { id } = this.posted[answered];
    this.onmessage({ data: { id, ok: true, n: 1 } });
  }
}

const piece = (x) => ({ start: [[x, 0]], end: [[x, 1]], dancers: [{ name: 'secret', color: '' }], links: [], pins: [], settings: {} });

test('while the worker is busy only the newest request waits; superseded answers are still passed on', () => {
  let worker;
  const answers = [];
  const client = new SolverClient((answer) => answers.push(answer), () => (worker = new FakeWorker()));
  const first = client.request(piece(1), { edit: 1 });
  client.request(piece(2), { edit: 2 });
  const third = client.request(piece(3), { edit: 3 });
  assert.equal(worker.posted.length, 1, 'one request in the worker at a time');
  assert.equal(worker.posted[0].id, first);
  assert.deepEqual(Object.keys(worker.posted[0].choreography).sort(), ['end', 'formations', 'pins', 'settings', 'start'], 'names stay on the page');
  worker.answer(0);
  assert.equal(worker.posted.length, 2);
  assert.equal(worker.posted[1].id, third, 'the second request was superseded by the third');
  assert.deepEqual(answers.map(({ id, current, context }) => [id, current, context.edit]), [[first, false, 1]]);
  worker.answer(1);
  assert.deepEqual(answers.at(-1).current, true);
  assert.deepEqual(answers.at(-1).context, { edit: 3 });
  assert.equal(client.inFlight, null);
  assert.equal(client.waiting, null);
});
