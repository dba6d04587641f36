'use strict';
// Web Worker entry (dist/evolve-worker.js): runs evolve/explore off the UI thread. With
// workers > 0 it starts nested evaluation workers (dist/evolve-eval-worker.js, the evolver's
// own Web Worker entry).
const { createEvolveService } = require('./evolve-service');

function evaluationWorkerChannel() {
  const worker = new Worker('evolve-eval-worker.js');
  return {
    post: (message) => worker.postMessage(message),
    onMessage: (fn) => { worker.onmessage = (event) => fn(event.data); },
    onError: (fn) => { worker.onerror = (event) => fn(new Error(`an evaluation worker failed: ${event.message || 'could not start'}`)); },
    terminate: () => worker.terminate(),
  };
}

const handle = createEvolveService({
  post: (message) => self.postMessage(message),
  spawn: typeof Worker === 'function' ? evaluationWorkerChannel : undefined,
});
self.onmessage = (event) => handle(event.data);
