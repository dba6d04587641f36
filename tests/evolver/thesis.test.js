'use strict';
// Reproductions of the thesis's evolution results at test-sized settings (fixed seeds). The
// documented full-size runs are in docs/table-4-1.md, docs/evolver.md and docs/santa-fe.md.
const { evolve } = require('../../evolver/evolve');
const { explore } = require('../../evolver/explore');
const { loadGrammar } = require('../../evolver/files-node');

jest.setTimeout(120000);

const visited = (visits) => visits.counts.filter((c) => c > 0).length;

// Table 4.1 (the mazes): tests/sim/mazes.test.js, and the 12 Table 4.2 searches in
// `npm run test:slow` (tools/design-worlds/verify.js --searches --check).

describe('Chapter 5: codelength separates interesting behaviours from dull ones (colour arena)', () => {
  test.each(['colours-example1', 'colours-example2'])('%s: GE top behaviours cover far more of the arena than the least interesting', async (name) => {
    const result = await evolve({
      grammar: loadGrammar(name), fitness: { kind: 'codelength', arenas: ['colour'], steps: 300 },
      runs: 1, generations: 4, population: 40, top: 5, seed: 2,
    });
    const best = result.top[0];
    const dull = result.bottom[0];
    expect(best.fitness).toBeGreaterThan(dull.fitness);
    expect(visited(best.visits)).toBeGreaterThan(3 * visited(dull.visits));
    // Each gallery entry is a distinct behaviour (a distinct visit grid).
    expect(new Set(result.top.map((t) => t.visits.counts.join(','))).size).toBe(result.top.length);
  });

  test('random search over a program\'s turn angles ranks by codelength (Interesting-Behaviours)', async () => {
    const program = 'ifelse (colour-ahead? green) [ left 30 ] [ forward ]\nifelse (colour-ahead? red) [ right 60 ] [ forward ]';
    const result = await explore({ program, samples: 80, top: 3, seed: 4, fitness: { steps: 300 } });
    expect(result.top[0].fitness).toBeGreaterThan(result.bottom[0].fitness);
    expect(visited(result.top[0].visits)).toBeGreaterThan(visited(result.bottom[0].visits));
  });
});

describe('Santa Fe trail with the classic GE grammar', () => {
  test('a short search eats far more food than random programs do', async () => {
    const result = await evolve({
      grammar: loadGrammar('santa-fe'), fitness: { kind: 'food', arenas: ['santa-fe'], steps: 615 },
      runs: 1, generations: 8, population: 100, seed: 3, selection: 'tournament', tournamentSize: 2,
    });
    const first = result.history[0];
    expect(result.best.fitness).toBeGreaterThan(first.mean * 3);
    expect(result.best.fitness).toBeGreaterThanOrEqual(20);
    expect(result.best.fitness).toBeLessThanOrEqual(89);
  });
});
