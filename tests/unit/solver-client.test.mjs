// SPDX-License-Identifier: MIT
// solver-client.js with a worker stand-in: one request at a time in the worker, only the newest
// waiting request sent next, every answer passed on with whether it is the newest and its context;
// a failed, silent, spent or cancelled worker replaced, its request answered and the next one sent.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { SolverClient } from '../../web/solver/solver-client.js';

class FakeWorker {
  constructor() {
    this.posted = [];
  }

  postMessage(message) {
    this.posted.push(message);
  }

  terminate() {
    this.terminated = true;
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
  const client = new SolverClient((answer) => answers.push(answer), { createWorker: () => (worker = new FakeWorker()) });
  const first = client.request(piece(1), { edit: 1 });
  client.request(piece(2), { edit: 2 });
  const third = client.request(piece(3), { edit: 3 });
  assert.equal(worker.posted.length, 1, 'one request in the worker at a time');
  assert.equal(worker.posted[0].id, first);
  assert.deepEqual(Object.keys(JSON.parse(worker.posted[0].text)).sort(), ['end', 'pins', 'settings', 'start'], 'names stay on the page');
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

// A client whose workers are all kept, newest last.
function clientWithWorkers(options = {}) {
  const workers = [];
  const answers = [];
  const progress = [];
  const client = new SolverClient((answer) => answers.push(answer), {
    createWorker: () => workers[workers.push(new FakeWorker()) - 1],
    onProgress: (p) => progress.push(p),
    ...options,
  });
  return { client, workers, answers, progress };
}

test('an error escaping the worker answers its request, replaces the worker and sends the next request there', () => {
  const { client, workers, answers } = clientWithWorkers();
  const first = client.request(piece(1), { edit: 1 });
  const second = client.request(piece(2), { edit: 2 });
  let prevented = false;
  workers[0].onerror({ message: 'boom', preventDefault: () => (prevented = true) });
  assert.ok(prevented);
  assert.equal(workers.length, 2);
  assert.ok(workers[0].terminated);
  assert.deepEqual(answers.map(({ id, ok, restarted, context }) => [id, ok, restarted, context.edit]), [[first, false, true, 1]]);
  assert.match(answers[0].message, /boom/);
  assert.equal(workers[1].posted[0].id, second, 'the waiting request goes to the new worker');
  // The old worker's late words are not heard; the new one's answer is.
  workers[0].onmessage({ data: { id: second, ok: true, n: 1 } });
  assert.equal(answers.length, 1);
  workers[1].answer(0);
  assert.deepEqual(answers.at(-1).id, second);
  assert.equal(client.inFlight, null);
  client.request(piece(3));
  assert.equal(workers[1].posted.length, 2, 'later requests are sent');
  client.cancel();
});

test('a worker that says its module is spent is replaced after its answer', () => {
  const { client, workers, answers } = clientWithWorkers();
  const id = client.request(piece(1));
  workers[0].onmessage({ data: { id, ok: false, message: 'the solver ran out of memory', restart: true } });
  assert.equal(workers.length, 2);
  assert.ok(workers[0].terminated);
  assert.equal(answers[0].restarted, true);
  client.request(piece(2));
  assert.equal(workers[1].posted.length, 1);
  client.cancel();
});

test('a worker silent past its budget is replaced; progress keeps it alive and is passed on', async () => {
  const { client, workers, answers, progress } = clientWithWorkers({ budgetMs: 60 });
  const id = client.request(piece(1), { edit: 1 });
  for (let pass = 1; pass <= 3; ++pass) {
    await new Promise((resolve) => setTimeout(resolve, 40));
    workers[0].onmessage({ data: { id, progress: { pass, error: 1 / pass } } });
  }
  assert.equal(workers.length, 1, 'passes reported in time keep the worker');
  assert.deepEqual(progress.map(({ pass, current, context }) => [pass, current, context.edit]), [[1, true, 1], [2, true, 1], [3, true, 1]]);
  await new Promise((resolve) => setTimeout(resolve, 120));
  assert.equal(workers.length, 2);
  assert.equal(answers[0].ok, false);
  assert.match(answers[0].message, /without finishing a pass/);
});

test('cancel stops the computation in flight and drops the waiting one', () => {
  const { client, workers, answers } = clientWithWorkers();
  client.request(piece(1));
  client.request(piece(2));
  client.cancel();
  assert.equal(client.busy, false);
  assert.ok(workers[0].terminated);
  assert.equal(workers[1].posted.length, 0);
  assert.deepEqual(answers.map(({ ok, cancelled }) => [ok, cancelled]), [[false, true]]);
  client.cancel();
  assert.equal(answers.length, 1, 'nothing to cancel, nothing answered');
});

test('reserve asks the worker to map memory, with no request and no answer awaited', () => {
  let worker;
  const client = new SolverClient(() => {}, { createWorker: () => (worker = new FakeWorker()) });
  client.reserve(1 << 20);
  assert.deepEqual(worker.posted, [{ reserve: 1 << 20 }]);
  assert.equal(client.busy, false);
  const id = client.request(piece(1));
  assert.equal(worker.posted[1].id, id, 'a request goes at once after it');
});
