'use strict';
// The thesis's Table 5.2: whole GE searches (runs × generations × population) with codelength
// fitness on 300-step colour-arena episodes, timed, next to the seconds NetLogo needed.
// Baseline, measured in the same run for the first row only (it stays quick): the same search
// with the phenotype cache off, so every behaviour is simulated, as NetLogo did.
const { evolve } = require('../../evolver/evolve');
const { loadGrammar } = require('../../evolver/files-node');

const { cpuSeconds } = require('../measure');

const ROWS = [
  { runs: 5, generations: 10, population: 100, thesisSeconds: 24.63 },
  { runs: 5, generations: 20, population: 100, thesisSeconds: 42.37 },
  { runs: 10, generations: 10, population: 200, thesisSeconds: 107.36 },
  { runs: 10, generations: 20, population: 200, thesisSeconds: 215.51 },
  { runs: 15, generations: 25, population: 250, thesisSeconds: 516.74 },
];

async function run({ quick, log }) {
  const grammar = loadGrammar('colours-example1'); // listing 5.4, Example 1
  const rows = [];
  // Untimed searches of the first row's size (other seeds) first, so the JIT has compiled the
  // simulator, the language and the engine: the rows then measure steady-state speed.
  for (const seed of [98, 99]) {
    await evolve({ grammar, runs: 5, generations: 10, population: 100, seed, fitness: { kind: 'codelength', arenas: ['colour'], steps: 300 } });
  }
  for (const [index, row] of (quick ? ROWS.slice(0, 1) : ROWS).entries()) {
    const { seconds, result } = await timedSearch(grammar, row, true);
    const ratio = Number((row.thesisSeconds / seconds).toFixed(1));
    const entry = { ...row, seconds: Number(seconds.toFixed(3)), ratio, evaluations: result.evaluations };
    log(`table 5.2: ${row.runs} runs × ${row.generations} gens × ${row.population}: ${seconds.toFixed(2)} s vs thesis ${row.thesisSeconds} s = ${ratio}× (${result.evaluations} simulated, the rest cached; target ≥ 50×)`);
    if (index === 0) {
      const uncached = await timedSearch(grammar, row, false);
      if (uncached.result.best.fitness !== result.best.fitness) throw new Error('table 5.2 baseline found a different best: not the same search');
      entry.baseline = { name: 'phenotype cache off', seconds: Number(uncached.seconds.toFixed(3)), evaluations: uncached.result.evaluations };
      entry.ratioToBaseline = Number((uncached.seconds / seconds).toFixed(2));
      log(`table 5.2 baseline (same search, phenotype cache off): ${uncached.seconds.toFixed(2)} s, ${uncached.result.evaluations} simulated; product = ${entry.ratioToBaseline}× baseline`);
    }
    rows.push(entry);
  }
  return rows;
}

async function timedSearch(grammar, row, cache) {
  const started = cpuSeconds();
  const result = await evolve({
    grammar, runs: row.runs, generations: row.generations, population: row.population, seed: 1, cache,
    fitness: { kind: 'codelength', arenas: ['colour'], steps: 300 },
  });
  return { seconds: cpuSeconds() - started, result };
}

module.exports = { key: 'table52', title: "Thesis Table 5.2: GE searches in the colour arena vs NetLogo's seconds", run };
