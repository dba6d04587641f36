'use strict';
// Child process of bench/parts/memory.js: one search, its peak memory sampled every generation,
// printed as one JSON line. Argument: the job as JSON ({population, generations, steps, seed}).
const { evolve } = require('../evolver/evolve');
const { loadGrammar } = require('../evolver/files-node');

const job = JSON.parse(process.argv[2]);
let rss = process.memoryUsage().rss;
let heap = 0;
const sample = () => {
  const m = process.memoryUsage();
  rss = Math.max(rss, m.rss);
  heap = Math.max(heap, m.heapUsed);
};
evolve({
  grammar: loadGrammar('santa-fe'), population: job.population, generations: job.generations, seed: job.seed,
  fitness: { kind: 'food', arenas: ['santa-fe'], steps: job.steps },
}, { onProgress: sample }).then((result) => {
  sample();
  process.stdout.write(JSON.stringify({ peakRssMB: rss / 2 ** 20, peakHeapMB: heap / 2 ** 20, evaluations: result.evaluations }) + '\n');
});
