'use strict';
// The thesis's Table 5.2: whole GE searches (runs × generations × population) with codelength
// fitness on 300-step colour-arena episodes, timed, next to the seconds NetLogo needed.
const { evolve } = require('../../evolver/evolve');
const { loadGrammar } = require('../../evolver/files-node');

// CPU time of this process, not wall time: the machine is shared, so wall time measures the others.
const cpuSeconds = () => { const u = process.cpuUsage(); return (u.user + u.system) / 1e6; };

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
  for (const row of quick ? ROWS.slice(0, 1) : ROWS) {
    const started = cpuSeconds();
    const result = await evolve({
      grammar, runs: row.runs, generations: row.generations, population: row.population, seed: 1,
      fitness: { kind: 'codelength', arenas: ['colour'], steps: 300 },
    });
    const seconds = cpuSeconds() - started;
    const ratio = Number((row.thesisSeconds / seconds).toFixed(1));
    rows.push({ ...row, seconds: Number(seconds.toFixed(3)), ratio, evaluations: result.evaluations });
    log(`table 5.2: ${row.runs} runs × ${row.generations} gens × ${row.population}: ${seconds.toFixed(2)} s vs thesis ${row.thesisSeconds} s = ${ratio}× (${result.evaluations} simulated, the rest cached; target ≥ 50×)`);
  }
  return rows;
}

module.exports = { key: 'table52', title: "Thesis Table 5.2: GE searches in the colour arena vs NetLogo's seconds", run };
