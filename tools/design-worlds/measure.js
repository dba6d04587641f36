'use strict';
// The measures a maze design is judged by (issue 14, docs/table-4-1.md): the published solution
// in its own maze against its Table 4.1 row, the share of random listing-4.1 programs that reach
// the goal, the Table 4.2 searches, and the solutions in each other's mazes. The design search,
// the tests and the documented figures all use these, so they measure the same thing.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { runEpisode, createEvaluator } = require('../../sim/episode');
const { evolve } = require('../../evolver/evolve');
const { loadGrammar } = require('../../evolver/files-node');
const { TABLE_4_1, TABLE_4_2, TARGETS } = require('./targets');
const { randomProgramsOf } = require('./random-programs');

const MAZES = Object.keys(TABLE_4_1);

/** The published solution of a maze ('maze1'…), as examples/ ships it. */
function solutionText(maze) {
  return fs.readFileSync(path.join(__dirname, `../../examples/${maze}-solution.txt`), 'utf8');
}

/** The counters Table 4.1 reports, for one program in one arena (built-in name or arena). */
function tableRow(program, arena, steps = TARGETS.steps) {
  const r = runEpisode({ program: typeof program === 'string' ? lang.parse(program) : program, arena, steps });
  return { goalReached: r.goalReached, steps: r.steps, turns: r.turns, obstacles: r.obstaclesDetected };
}

/** Relative error of each counter against the maze's Table 4.1 row. */
function rowErrors(row, maze) {
  const t = TABLE_4_1[maze];
  return { steps: Math.abs(row.steps - t.steps) / t.steps, turns: Math.abs(row.turns - t.turns) / t.turns, obstacles: Math.abs(row.obstacles - t.obstacles) / t.obstacles };
}

/** `count` distinct random listing-4.1 programs, as `evolve` draws its first population. */
const randomPrograms = (count, seed) => randomProgramsOf('maze', count, seed);

/** Which of the programs reach the arena's goal within the budget, and their share. */
function goalShare(arena, programs, steps = TARGETS.steps) {
  const evaluate = createEvaluator({ arena, steps });
  const reachers = programs.filter((p) => evaluate(p.compiled).goalReached);
  return { reached: reachers.length, of: programs.length, share: reachers.length / programs.length, reachers };
}

/** Every published solution in every maze: rows[solutionMaze][arenaMaze]. */
function crossRuns(arenas = Object.fromEntries(MAZES.map((m) => [m, m]))) {
  return Object.fromEntries(MAZES.map((sol) => [sol, Object.fromEntries(MAZES.map((m) => [m, tableRow(solutionText(sol), arenas[m])]))]));
}

/**
 * One Table 4.1 experiment: GE with the maze's Table 4.2 row, eq. 4.2 fitness, on one thread,
 * and the best program replayed for its counters.
 */
async function thesisSearch(maze, seed, arena = maze) {
  const result = await evolve({
    grammar: loadGrammar('maze'), fitness: { kind: 'maze', arenas: [arena], steps: TARGETS.steps }, seed, ...TABLE_4_2[maze],
  });
  return { seed, phenotype: result.best.phenotype, fitness: result.best.fitness, ...tableRow(result.best.phenotype, arena) };
}

/** Whether an evolved best's steps are within the factor of the thesis's, either way. */
function withinFactor(steps, maze, factor = TARGETS.evolvedFactor) {
  const t = TABLE_4_1[maze].steps;
  return steps >= t / factor && steps <= t * factor;
}

module.exports = { MAZES, solutionText, tableRow, rowErrors, randomPrograms, goalShare, crossRuns, thesisSearch, withinFactor };
