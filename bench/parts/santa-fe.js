'use strict';
// Santa Fe trail evaluations per second: distinct random programs from the classic GE grammar,
// each turned into a program as the evolver does (from its derivation's terminals, no text
// round trip), compiled and run for 600 steps (the Langdon & Poli / DEAP / GEVA budget).
// Baseline, measured in the same run on the same programs: a plain tree-walking ant
// (bench/baselines/santa-fe-tree.js), parsing each program and walking its tree.
const { loadGrammar } = require('../../evolver/files-node');
const { mapGenome } = require('../../evolver/mapper');
const { createFitness } = require('../../evolver/fitness');
const { createRandom } = require('../../evolver/random');
const { getArena } = require('../../sim/arenas');
const { parseAnt, createAntRunner } = require('../baselines/santa-fe-tree');

const { cpuSeconds } = require('../measure');

const STEPS = 600;

/** Distinct programs as the evolver hands them to its evaluator: {phenotype, terminals}. */
function distinctPrograms(grammar, count, seed) {
  const random = createRandom(seed);
  const programs = new Map();
  for (let tries = 0; programs.size < count && tries < count * 50; tries++) {
    const genome = Array.from({ length: 10 + random.int(60) }, () => random.int(256));
    const { phenotype, terminals } = mapGenome(grammar, genome, { maxWraps: 10, withTerminals: true });
    if (phenotype !== null && !programs.has(phenotype)) programs.set(phenotype, { phenotype, terminals });
  }
  return [...programs.values()];
}

const CHUNKS = 4; // the product and the baseline take turns over quarters of the programs

async function run({ quick, log }) {
  const count = quick ? 2000 : 20000;
  const grammar = loadGrammar('santa-fe');
  const all = distinctPrograms(grammar, 2 * count, 1);
  const evaluate = createFitness({ kind: 'food', arenas: ['santa-fe'], steps: STEPS }, { terminals: grammar.terminals });
  const walk = createAntRunner(getArena('santa-fe'));
  const treeWalk = (p) => walk(parseAnt(p.phenotype), STEPS);
  const product = (p) => evaluate(p.phenotype, p).fitness;
  // An untimed pass of each over other programs warms the JIT.
  for (const p of all.slice(count)) { product(p); treeWalk(p); }
  const programs = all.slice(0, count);
  // Taking turns, both see the same drift in the load of a shared machine.
  const timed = { product: { seconds: 0, food: 0 }, baseline: { seconds: 0, food: 0 } };
  for (let k = 0; k < CHUNKS; k += 1) {
    const chunk = programs.slice((k * count) / CHUNKS, ((k + 1) * count) / CHUNKS);
    timeFood(timed.product, product, chunk);
    timeFood(timed.baseline, treeWalk, chunk);
  }
  const { seconds, food } = timed.product;
  const evaluationsPerSecond = Math.round(programs.length / seconds);
  log(`santa fe: ${programs.length} distinct programs × ${STEPS} steps in ${seconds.toFixed(2)} s = ${evaluationsPerSecond} evaluations/s (mean food ${(food / programs.length).toFixed(1)}; target ≥ 10,000/s)`);
  if (timed.baseline.food !== food) throw new Error(`santa fe baseline ate ${timed.baseline.food} food, the product ${food}: not the same work`);
  const baseline = { name: 'tree-walking interpreter', perSecond: Math.round(programs.length / timed.baseline.seconds) };
  const ratioToBaseline = Number((evaluationsPerSecond / baseline.perSecond).toFixed(2));
  log(`santa fe baseline (${baseline.name}, same programs, same food): ${baseline.perSecond} evaluations/s; product = ${ratioToBaseline}× baseline`);
  return { evaluationsPerSecond, evaluations: programs.length, steps: STEPS, seconds, baseline, ratioToBaseline };
}

/** Runs eat(program) over the programs, adding the CPU seconds and the food eaten to into. */
function timeFood(into, eat, programs) {
  const started = cpuSeconds();
  for (const p of programs) into.food += eat(p);
  into.seconds += cpuSeconds() - started;
}

module.exports = { key: 'santaFe', title: 'Santa Fe trail evaluations per second (600 steps)', run };
