'use strict';
// Reproductions of the thesis's evolution results at test-sized settings (fixed seeds). The
// documented full-size runs are in docs/evolver.md and docs/santa-fe.md.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { evolve } = require('../../evolver/evolve');
const { explore } = require('../../evolver/explore');
const { loadGrammar } = require('../../evolver/files-node');

jest.setTimeout(120000);

const visited = (visits) => visits.counts.filter((c) => c > 0).length;

describe('Table 4.1: evolving maze solvers (eq. 4.2 fitness, listing 4.1 grammar)', () => {
  const MAZE = loadGrammar('maze');
  const reachesGoal = (phenotype, arena) => runEpisode({ program: lang.parse(phenotype), arena, steps: 1000 }).goalReached;

  // Table 4.2's Maze III row (gap 0.89, crossover 0.90, mutation 0.97), scaled down for the test.
  // Maze I and II of sim/arenas are far harder for random programs than Maze III (docs/evolver.md),
  // so at test scale only Maze III is expected to be solved in every run.
  test.each([1, 2, 3, 4])('Maze III, seed %i: the best program reaches the goal', async (seed) => {
    const result = await evolve({
      grammar: MAZE, fitness: { kind: 'maze', arenas: ['maze3'], steps: 1000 },
      runs: 2, generations: 5, population: 100, seed, generationGap: 0.89, crossover: 0.9, mutation: 0.97,
    });
    expect(reachesGoal(result.best.phenotype, 'maze3')).toBe(true);
    const episode = runEpisode({ program: lang.parse(result.best.phenotype), arena: 'maze3', steps: 1000 });
    expect(result.best.fitness).toBe(episode.fitness.maze); // eq. 4.2, goal bonus included
    // Without the goal, Ms − Cs = 0 and the penalties make eq. 4.2 ≤ 0: > 0 means the bonus was earned.
    expect(result.best.fitness).toBeGreaterThan(0);
  });

  test.each(['maze1', 'maze2'])('%s: evolution started from the thesis solution (examples/) keeps a goal-reaching program', async (arena) => {
    const solution = fs.readFileSync(path.join(__dirname, `../../examples/${arena}-solution.txt`), 'utf8');
    const result = await evolve({
      grammar: MAZE, fitness: { kind: 'maze', arenas: [arena], steps: 1000 }, startPrograms: [solution],
      runs: 1, generations: 3, population: 30, seed: 1, generationGap: 0.87, crossover: 0.94, mutation: 0.92,
    });
    expect(result.history[0].best).toBeGreaterThan(5000);
    expect(reachesGoal(result.best.phenotype, arena)).toBe(true);
  });
});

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
