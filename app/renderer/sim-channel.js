'use strict';
// The editor's end of the simulator messages. It prefers a Web Worker (the page stays
// responsive); where a worker cannot start (a file:// page, a strict host) the same service
// answers on the main thread. Either way run() resolves with an episode to replay, {frames, result},
// for several robots the race's (robots/race.js teamEpisode).
const { handleSimMessage } = require('./sim-service');
const { teamEpisode } = require('./robots/race');

class SimError extends Error {
  /** @param {{message: string, code?, vars?, line?, col?, detail?}} reply the error's words, its code when the program raised it */
  constructor({ message, code, vars, line, col, detail }) {
    super(message);
    this.name = 'SimError';
    this.userFacing = true;
    Object.assign(this, code ? { code, vars, line, col, detail } : {});
  }
}

/**
 * The worker starts with the first run (or start()), not with the page: four workers compiling
 * their bundles at once made the page's own load wait for the CPU.
 * @param {{createWorker?: () => Worker|null}} options
 */
function createSimChannel({ createWorker = () => null } = {}) {
  const pending = new Map();
  let nextId = 1;
  let worker = null;
  let started = false;

  function receive(reply) {
    const call = pending.get(reply.id);
    if (!call) return;
    pending.delete(reply.id);
    if (reply.type === 'done') call.resolve(reply.team ? teamEpisode(reply.team) : { frames: reply.frames, result: reply.result });
    else call.reject(new SimError(reply));
  }

  const runHere = (message) => Promise.resolve().then(() => receive(handleSimMessage(message)));

  function start() {
    if (started) return;
    started = true;
    try {
      worker = createWorker();
    } catch {
      worker = null;
    }
    if (!worker) return;
    worker.onmessage = (event) => receive(event.data);
    worker.onerror = (event) => {
      // The worker could not load: answer everything waiting, and all later runs, here.
      if (event && event.preventDefault) event.preventDefault();
      worker.terminate();
      worker = null;
      for (const call of pending.values()) runHere(call.message);
    };
  }

  return {
    get usesWorker() {
      start();
      return worker !== null;
    },
    /** Starts the worker ahead of the first run (when the page is idle), so that run does not wait for it. */
    start,
    /** @param {{program, arena, profile, seed, steps}} request */
    run(request) {
      start();
      const message = { type: 'run', id: nextId++, ...request };
      return new Promise((resolve, reject) => {
        pending.set(message.id, { resolve, reject, message });
        if (worker) worker.postMessage(message);
        else runHere(message);
      });
    },
  };
}

module.exports = { createSimChannel, SimError };
