'use strict';
// Node glue for the worker pool: evaluation workers are worker_threads running worker-node.js.
const path = require('path');
const { createPool } = require('./pool');

const WORKER_FILE = path.join(__dirname, 'worker-node.js');

function spawnThread() {
  const { Worker } = require('worker_threads'); // loaded only when a search asks for workers
  const worker = new Worker(WORKER_FILE);
  return {
    post: (msg) => worker.postMessage(msg),
    onMessage: (fn) => worker.on('message', fn),
    onError: (fn) => worker.on('error', fn),
    terminate: () => worker.terminate(),
  };
}

/** createPool with worker_threads; custom fitness modules are loaded with require. */
function createNodePool({ workers = 0, fitness, terminals }) {
  return createPool({ workers, fitness, terminals, spawn: spawnThread, loadModule: (file) => require(path.resolve(file)) });
}

module.exports = { createNodePool };
