'use strict';
// Santa Fe trail evaluations per second: distinct random programs from the classic GE grammar,
// each parsed, compiled and run for 600 steps (the Langdon & Poli / DEAP / GEVA budget).
// Baseline, measured in the same run on the same programs: a plain tree-walking ant
// (bench/baselines/santa-fe-tree.js), parsing each program and walking its tree.
const { loadGrammar } = require('../../evolver/files-node');
const { mapGenome } = require('../../evolver/mapper');
const { createFitness } = require('../../evolver/fitness');
const { createRandom } = require('../../evolver/random');
const { evolve } = require('../../evolver/evolve');
const { getArena } = require('../../sim/arenas');
const { parseAnt, createAntRunner } = require('../baselines/santa-fe-tree');

const STEPS = 600;

// CPU time of this process, not wall time: the machine is shared, so wall time measures the others.
const cpuSeconds = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };

function distinctPrograms(count, seed) {
  const grammar = loadGrammar('santa-fe');
  const random = createRandom(seed);
  const programs = new Set();
  for (let tries = 0; programs.size < count && tries < count * 50; tries++) {
    const genome = Array.from({ length: 10 + random.int(60) }, () => random.int(256));
    const { phenotype } = mapGenome(grammar, genome, { maxWraps: 10 });
    if (phenotype !== null) programs.add(phenotype);
  }
  return [...programs];
}

async function run({ quick, log }) {
  const count = quick ? 2000 : 20000;
  const all = distinctPrograms(2 * count, 1);
  const evaluate = createFitness({ kind: 'food', arenas: ['santa-fe'], steps: STEPS });
  for (const p of all.slice(count)) evaluate(p); // an untimed pass over other programs warms the JIT
  const programs = all.slice(0, count);
  const started = cpuSeconds();
  let food = 0;
  for (const p of programs) food += evaluate(p).fitness;
  const seconds = cpuSeconds() - started;
  const evaluationsPerSecond = Math.round(programs.length / seconds);
  log(`santa fe: ${programs.length} distinct programs × ${STEPS} steps in ${seconds.toFixed(2)} s = ${evaluationsPerSecond} evaluations/s (mean food ${(food / programs.length).toFixed(1)}; target ≥ 10,000/s)`);
  const baseline = measureTreeWalker(all, count);
  if (baseline.food !== food) throw new Error(`santa fe baseline ate ${baseline.food} food, the product ${food}: not the same work`);
  const ratioToBaseline = Number((evaluationsPerSecond / baseline.perSecond).toFixed(2));
  log(`santa fe baseline (${baseline.name}, same programs, same food): ${baseline.perSecond} evaluations/s; product = ${ratioToBaseline}× baseline`);
  const report = {
    evaluationsPerSecond, evaluations: programs.length, steps: STEPS, seconds,
    baseline: { name: baseline.name, perSecond: baseline.perSecond }, ratioToBaseline,
  };
  if (!quick) report.memory = await peakMemory(log);
  return report;
}

/** The tree-walking ant on the same programs (warmed on the others first, as the product is). */
function measureTreeWalker(all, count) {
  const run = createAntRunner(getArena('santa-fe'));
  for (const p of all.slice(count)) run(parseAnt(p), STEPS);
  const started = cpuSeconds();
  let food = 0;
  for (const p of all.slice(0, count)) food += run(parseAnt(p), STEPS);
  const seconds = cpuSeconds() - started;
  return { name: 'tree-walking interpreter', perSecond: Math.round(count / seconds), food };
}

/** Peak heap and RSS of a population 1,000 × 100 generations search (target: under 300 MB). */
async function peakMemory(log) {
  let heapMB = 0;
  let rssMB = 0;
  const sample = () => {
    const m = process.memoryUsage();
    heapMB = Math.max(heapMB, m.heapUsed / 2 ** 20);
    rssMB = Math.max(rssMB, m.rss / 2 ** 20);
  };
  const result = await evolve({
    grammar: loadGrammar('santa-fe'), population: 1000, generations: 100, seed: 1,
    fitness: { kind: 'food', arenas: ['santa-fe'], steps: STEPS },
  }, { onProgress: sample });
  const memory = { population: 1000, generations: 100, peakHeapMB: Math.round(heapMB), peakRssMB: Math.round(rssMB), evaluations: result.evaluations };
  log(`santa fe memory: population 1000 × 100 generations, peak heap ${memory.peakHeapMB} MB, peak RSS ${memory.peakRssMB} MB (target < 300 MB)`);
  return memory;
}

module.exports = { key: 'santaFe', title: 'Santa Fe trail evaluations per second (600 steps)', run };
