'use strict';
// The panel's end of the evolution worker: start a job, hear its progress, stop it. Where no
// worker can start (a file:// page) the same service runs on this thread, slower but working.
const { createEvolveService } = require('./evolve-service');

/**
 * @param {{createWorker: () => Worker|null}} options
 * @returns {{start(job, handlers): {stop(), shown()}, usesWorker: boolean}}
 *   handlers: {onProgress(event), onBest(message), onDone(message), onError(message)}
 */
function createEvolveClient({ createWorker }) {
  let worker; // started with the first job, not with the page (as sim-channel.js)
  let local = null;
  let handlers = null;
  const receive = (message) => {
    if (!handlers) return;
    const current = handlers;
    if (message.type === 'progress') current.onProgress(message.event);
    else if (message.type === 'best') current.onBest(message);
    else if (message.type === 'done' || message.type === 'error') {
      handlers = null;
      (message.type === 'done' ? current.onDone : current.onError)(message);
    }
  };
  function start() {
    if (worker !== undefined) return;
    try {
      worker = createWorker();
    } catch {
      worker = null;
    }
    if (worker) worker.onmessage = (event) => receive(event.data);
    else local = createEvolveService({ post: receive });
  }
  const send = (message) => {
    start();
    if (worker) worker.postMessage(message);
    else local(message);
  };

  return {
    get usesWorker() {
      start();
      return worker !== null;
    },
    get running() { return handlers !== null; },
    start(job, nextHandlers) {
      if (handlers) throw new Error('an evolution is already running');
      handlers = nextHandlers;
      send({ type: 'start', job });
      return {
        stop: () => send({ type: 'stop' }),
        /** The last best's replay has been shown: the worker may send the next (evolve-service.js). */
        shown: () => send({ type: 'shown' }),
      };
    },
  };
}

module.exports = { createEvolveClient };
