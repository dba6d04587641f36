'use strict';
// Web Worker entry (bundled by the app): one evaluation worker (protocol in worker-core.js).
// Custom fitness modules are not loadable here; the app passes built-in fitness specs.
/* global self */
const { createWorkerCore } = require('./worker-core');

const handle = createWorkerCore();
self.onmessage = (event) => self.postMessage(handle(event.data));
