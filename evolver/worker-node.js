'use strict';
// worker_threads entry: one evaluation worker (protocol in worker-core.js). Node-only glue.
const path = require('path');
const { parentPort } = require('worker_threads');
const { createWorkerCore } = require('./worker-core');

const handle = createWorkerCore({ loadModule: (file) => require(path.resolve(file)) });
parentPort.on('message', (msg) => parentPort.postMessage(handle(msg)));
