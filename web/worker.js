// worker.js: the solver in a Web Worker, so a long computation never blocks drawing or input.
// Receives {id, choreography}; answers {id, ok: true, n, frames, times?, passes, error, history,
// milliseconds} (frames, times and history as transferred Float64Arrays) or {id, ok: false, message}.
import { createSolver, SambaError } from './samba.js';

const solverReady = createSolver();

self.onmessage = async ({ data: { id, choreography } }) => {
  try {
    const solver = await solverReady;
    const began = performance.now();
    const result = solver.solveFlat(choreography);
    const milliseconds = performance.now() - began;
    const transfer = [result.frames.buffer, result.history.buffer];
    if (result.times) transfer.push(result.times.buffer);
    self.postMessage({ id, ok: true, ...result, milliseconds }, transfer);
  } catch (error) {
    const message = error instanceof SambaError ? error.message : `the solver failed: ${error?.message ?? error}`;
    self.postMessage({ id, ok: false, message });
  }
};
