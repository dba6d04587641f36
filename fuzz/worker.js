'use strict';
// One fuzz target in a worker thread, so the runner can stop a hung input and carry on: the index
// being run is kept in shared memory for the runner's watchdog to read.
const { workerData, parentPort } = require('worker_threads');
const { loadTargets, fuzzTarget } = require('./index');

const { targetName, seed, from, to, progress } = workerData;
const cell = new Int32Array(progress);
const target = loadTargets().find((t) => t.name === targetName);
const result = fuzzTarget(target, { seed, from, to, onStart: (i) => Atomics.store(cell, 0, i) });
parentPort.postMessage(result);
