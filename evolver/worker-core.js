'use strict';
// The message protocol of an evaluation worker, shared by the worker_threads glue
// (worker-node.js) and the Web Worker glue (worker-web.js):
//   {type:'init', id, fitness: spec, terminals?: grammar.terminals}  → {type:'ready', id}
//   {type:'evaluate', id, jobs:[{phenotype, seed, terminals?}]}    → {type:'results', id, results:[{fitness, key} | {invalid}]}
// A job's `terminals` (its derivation's terminal indices) let the worker skip re-reading the text.
//   any failure                              → {type:'error', id, message, userFacing}
const { createFitness } = require('./fitness');

/** Keeps what the GA needs from an evaluation: the score and the behaviour's key, not its grid. */
function slim(result) {
  return result.invalid ? { invalid: result.invalid } : { fitness: result.fitness, key: result.key };
}

function createWorkerCore({ loadModule } = {}) {
  let evaluate = null;
  return function handle(msg) {
    try {
      if (msg.type === 'init') {
        evaluate = createFitness(msg.fitness, { loadModule, terminals: msg.terminals });
        return { type: 'ready', id: msg.id };
      }
      if (msg.type === 'evaluate') {
        if (!evaluate) throw new Error('evaluate before init');
        return { type: 'results', id: msg.id, results: msg.jobs.map((job) => slim(evaluate(job.phenotype, job))) };
      }
      throw new Error(`unknown message type ${JSON.stringify(msg.type)}`);
    } catch (err) {
      return { type: 'error', id: msg.id, message: err && err.message ? err.message : String(err), userFacing: Boolean(err && err.userFacing) };
    }
  };
}

module.exports = { createWorkerCore, slim };
