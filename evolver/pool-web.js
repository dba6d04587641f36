'use strict';
// Browser glue for the worker pool: evaluation workers are Web Workers running the app's bundle
// of worker-web.js (its URL is the app's to give). Same interface and results as pool-node.js.
const { createPool } = require('./pool');

/** A pool channel over one Web Worker; `WorkerClass` is the page's Worker (injectable for tests). */
function webWorkerChannel(url, WorkerClass) {
  const worker = new WorkerClass(url);
  return {
    post: (msg) => worker.postMessage(msg),
    onMessage: (fn) => worker.addEventListener('message', (event) => fn(event.data)),
    onError: (fn) => worker.addEventListener('error', (event) => fn(new Error(event.message || 'worker failed'))),
    terminate: () => worker.terminate(),
  };
}

/** @param {{workers: number, fitness: Object, workerUrl: string, WorkerClass?: Function}} options */
function createWebPool({ workers, fitness, workerUrl, WorkerClass = globalThis.Worker }) {
  return createPool({ workers, fitness, spawn: () => webWorkerChannel(workerUrl, WorkerClass) });
}

module.exports = { createWebPool, webWorkerChannel };
