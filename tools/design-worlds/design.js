'use strict';
// The layout search (issue 14): hill climbing over wall layouts, scoring each layout by the best
// goal patch it offers. For a layout the search runs the maze's published solution once without a
// goal and reads, for every lattice cell, the step at which the robot first enters it and the
// turns and obstacles counted by then: a goal patch in that cell would end the run right there
// with exactly those counters. The cells whose counters are within 10 % of Table 4.1 are the
// candidates; among them it prefers the one that few random listing-4.1 programs visit (the
// share near the maze's target, read from their visit counts in one goalless run each), that the
// other mazes' solutions never visit, and that no random program reaches much faster than the
// thesis's solution did.
const lang = require('../../lang');
const { runEpisode, createEvaluator } = require('../../sim/episode');
const { TABLE_4_1, TARGETS, turnFloor } = require('./targets');
const { solutionText } = require('./measure');
const { LATTICE, arenaOf, freeCells, mutate } = require('./layout');
const { routeMap, stepsTo } = require('./route');

// The shortest route to the goal, as a share of the thesis's steps, below which a goal patch is
// refused. Evolved memoryless programs took about twice the shortest route in trial designs,
// so 0.3 leaves room for the evolved best to stay above half the thesis's steps.
const ROUTE_FRACTION = 0.3;

/** Per visit cell: the first step the program's robot is in it, and the counters by then. */
function firstEntries(program, arena) {
  const { frames } = runEpisode({ program, arena, steps: TARGETS.steps, trace: true });
  const cols = arena.width / LATTICE;
  const entries = new Map();
  let turns = 0;
  let obstacles = 0;
  frames.forEach((f, i) => {
    if (f.action === 'left' || f.action === 'right' || f.action === 'turn-around') turns += 1;
    if (f.obstacle) obstacles += 1;
    const cell = Math.floor(f.y / LATTICE) * cols + Math.floor(f.x / LATTICE);
    if (!entries.has(cell)) entries.set(cell, { steps: i + 1, turns, obstacles });
  });
  return entries;
}

/** The worst relative error of a row against Table 4.1, leaving out a turn count no run can meet. */
function rowError(row, maze) {
  const t = TABLE_4_1[maze];
  const floor = turnFloor(solutionText(maze)) * t.steps;
  const errors = [Math.abs(row.steps - t.steps) / t.steps, Math.abs(row.obstacles - t.obstacles) / t.obstacles];
  if (floor <= t.turns * (1 + TARGETS.tolerance)) errors.push(Math.abs(row.turns - t.turns) / t.turns);
  return Math.max(...errors);
}

const parsedSolutions = new Map();
const solution = (maze) => {
  if (!parsedSolutions.has(maze)) parsedSolutions.set(maze, lang.parse(solutionText(maze)));
  return parsedSolutions.get(maze);
};

/** Cells each program visits within the budget (one goalless episode each). */
function visitedCells(arena, programs) {
  const evaluate = createEvaluator({ arena, steps: TARGETS.steps });
  return programs.map((p) => {
    const { counts } = evaluate(p.compiled).visits;
    const cells = new Set();
    for (let c = 0; c < counts.length; c++) if (counts[c] > 0) cells.add(c);
    return cells;
  });
}

/**
 * Scores a layout for `maze` (lower is better; below 1 meets every target the search can see).
 * @param {{programs, targetShare, others: string[], inLine?: boolean, routeFraction?: number}} options
 */
function scoreLayout(layout, maze, { programs, targetShare, others, inLine = false, routeFraction = ROUTE_FRACTION }) {
  const arena = arenaOf(layout);
  const own = firstEntries(solution(maze), arena);
  const cols = layout.size / LATTICE;
  const free = new Set(freeCells(layout).map(({ x, y }) => (y / LATTICE) * cols + x / LATTICE));
  let closest = Infinity;
  const candidates = [];
  for (const [cell, row] of own) {
    if (!free.has(cell)) continue;
    const error = rowError(row, maze);
    closest = Math.min(closest, error);
    if (error <= TARGETS.tolerance * 0.8) candidates.push({ cell, row, error }); // a margin for the replay
  }
  if (candidates.length === 0) return { score: 100 + closest };
  // A goal any robot can reach in under half the thesis's steps would let GE beat them by 2×.
  const goalOf = (cell) => ({ x: (cell % cols) * LATTICE, y: Math.floor(cell / cols) * LATTICE, w: LATTICE, h: LATTICE });
  const needed = TABLE_4_1[maze].steps * routeFraction;
  const routes = routeMap(layout);
  for (const c of candidates) c.route = stepsTo(routes, goalOf(c.cell));
  const far = candidates.filter((c) => c.route >= needed);
  if (far.length === 0) return { score: 50 + 1 - Math.max(...candidates.map((c) => c.route)) / needed };
  const crossed = new Set();
  for (const other of others) for (const cell of firstEntries(solution(other), arena).keys()) crossed.add(cell);
  const visits = visitedCells(arena, programs);
  const start = layout.start;
  const scored = far.map((c) => {
    const reachers = programs.filter((_, i) => visits[i].has(c.cell));
    const share = reachers.length / programs.length;
    const goal = { x: (c.cell % cols) * LATTICE, y: Math.floor(c.cell / cols) * LATTICE };
    const aligned = Math.abs(goal.y + LATTICE / 2 - start.y) < LATTICE || Math.abs(goal.x + LATTICE / 2 - start.x) < LATTICE;
    let score = share === 0 ? 5 : Math.abs(Math.log(share / targetShare));
    if (share > TARGETS.maxRandomShare * 0.8) score += 5;
    if (crossed.has(c.cell)) score += 2;
    if (inLine && !aligned) score += 0.2;
    return { score, share, goal, row: c.row, crossedBy: crossed.has(c.cell), reachers };
  }).sort((a, b) => a.score - b.score);
  // The fastest random reacher stands in for what GE will find: it must not be far quicker
  // than the thesis's solution (the evolved best within 2× of its steps).
  for (const c of scored.slice(0, 3)) {
    const evaluate = createEvaluator({ arena: arenaOf(layout, { goal: c.goal }), steps: TARGETS.steps });
    c.fastest = Math.min(...c.reachers.map((p) => evaluate(p.compiled).steps));
    if (c.fastest < TABLE_4_1[maze].steps * 0.6) c.score += 3;
    delete c.reachers;
  }
  const best = scored.slice(0, 3).sort((a, b) => a.score - b.score)[0];
  return best;
}

/** Hill climbing from `layout` for `iterations` mutations; returns the best layout and its score. */
function climb(layout, maze, options, { rng, iterations, maxWalls, onImprove = () => {} }) {
  let current = { layout, ...scoreLayout(layout, maze, options) };
  for (let i = 0; i < iterations; i++) {
    const next = mutate(current.layout, rng, { maxWalls });
    const scored = { layout: next, ...scoreLayout(next, maze, options) };
    if (scored.score <= current.score) {
      if (scored.score < current.score) onImprove(scored, i);
      current = scored;
    }
  }
  return current;
}

module.exports = { firstEntries, rowError, scoreLayout, climb };
