'use strict';
// The episode runner: one program, one arena, one robot profile, a step budget and a seed in;
// the counters, scores, visit counts and path out (the CLI contract of `evobot run`). The loop is
// the one program loop (run-program.js) over the simulated robot (sim-robot.js); it serves the
// CLI, the evolver's workers and the app, whose animation replays its frames.
// No DOM, no Node built-ins, no wall clock: the same inputs give the same result everywhere.
const lang = require('../lang');
const { createWorld } = require('./world');
const { makeProfile } = require('./profile');
const { getArena } = require('./arenas');
const { simRobotOf } = require('./sim-robot');
const { runProgram } = require('./run-program');
const { antActions, runAnt } = require('./grid-ant');
const { MAX_STEPS } = require('./limits');

function compiledOf(program) {
  return program && program.type === 'Program' ? lang.compile(program) : program;
}

function resolveArena(arena) {
  return typeof arena === 'string' ? getArena(arena) : arena;
}

/**
 * Runs one episode on a prepared world (reset to the seed's start) and returns the result.
 * @param {object} world      from createWorld
 * @param {object} compiled   from lang.compile
 * @param {{steps:number, seed:number, omega:number, trace:boolean, path:boolean, cycles:boolean, observe?:object}} options
 *   cycles: detect a periodic tail and extrapolate it (results are identical either way);
 *   observe: if given, receives {cycle: {at, period}} when a tail was extrapolated (tests, benchmarks)
 */
function simulate(world, compiled, { steps, seed, omega, trace, path: wantPath, cycles, observe, antPath = true, ownVisits = false }) {
  const robot = simRobotOf(world);
  robot.prepare(compiled, { trace, path: wantPath });
  // An untraced grid ant in the Santa Fe vocabulary takes the one-loop fast path (grid-ant.js).
  const moves = antPath && world.kind === 'grid' && !trace && !wantPath ? antActions(compiled) : null;
  const budget = { steps, seed, omega, cycles: cycles && robot.cyclesSafe, observe };
  const run = moves ? runAnt(world, robot, compiled, moves, budget) : runProgram(compiled, robot, budget);
  return episodeResult(world, robot, run, { steps, omega, path: wantPath, ownVisits });
}

/**
 * The result `evobot run` prints, from a robot's world and its run of the program loop.
 * ownVisits: the visit counts are the world's own array (no copy), valid until its next run.
 */
function episodeResult(world, robot, run, { steps, omega, path, ownVisits = false }) {
  const counts = world.visits.counts;
  const result = {
    goalReached: run.goalReached,
    steps: run.steps,
    maxSteps: steps,
    moves: run.moves,
    turns: run.turns,
    obstaclesDetected: run.obstaclesDetected,
    bumps: run.bumps,
    foodEaten: world.foodEaten(),
    fitness: { maze: run.maze, codelength: run.codelength, omega },
    visits: { width: world.visits.width, height: world.visits.height, counts: path ? Array.from(counts) : ownVisits ? counts : counts.slice() },
  };
  if (robot.poses && path) result.path = robot.poses;
  if (robot.frames) result.frames = robot.frames;
  return result;
}

function normaliseOptions({ steps = 300, seed = 0, omega = 1 }) {
  if (!Number.isInteger(steps) || steps < 0 || steps > MAX_STEPS) throw new RangeError(`steps must be a whole number in [0, ${MAX_STEPS}], got ${steps}`);
  if (!Number.isInteger(seed)) throw new RangeError(`seed must be a whole number, got ${seed}`);
  if (!(omega > 0)) throw new RangeError(`omega must be a positive number, got ${omega}`);
  return { steps, seed, omega };
}

/**
 * One episode with everything the CLI prints (path) and, with trace, one frame per step.
 * @param {{program, arena, profile?, steps?, seed?, omega?, trace?, cycleDetection?, observe?}} options
 *   program: a Program AST or lang.compile output; arena: a validated arena or a built-in name
 */
function runEpisode({ program, arena, profile = makeProfile(), trace = false, cycleDetection = true, observe, ...rest }) {
  const { steps, seed, omega } = normaliseOptions(rest);
  // A robot with noise changes nothing about cycle safety (draws are part of the state), so
  // detection stays on; it simply never fires while the generators are being drawn from.
  const world = createWorld(resolveArena(arena), profile, { seed });
  return simulate(world, compiledOf(program), { steps, seed, omega, trace, path: true, cycles: cycleDetection, observe });
}

/**
 * The evolver's fast path: one world built once, reset per evaluation; results carry no path.
 * antPath: false keeps a grid ant's program on the general loop (tests compare the two);
 * ownVisits: each result's visits.counts is the world's own array, overwritten by the next
 * run (no 4 KB copy per episode; for callers that read it at once, as the evolver's fitness).
 * @returns {(program) => object}
 */
function createEvaluator({ arena, profile = makeProfile(), cycleDetection = true, observe, antPath = true, ownVisits = false, ...rest }) {
  const { steps, seed, omega } = normaliseOptions(rest);
  const world = createWorld(resolveArena(arena), profile, { seed });
  return function evaluate(program) {
    world.reset({ seed });
    if (observe) delete observe.cycle;
    return simulate(world, compiledOf(program), { steps, seed, omega, trace: false, path: false, cycles: cycleDetection, observe, antPath, ownVisits });
  };
}

module.exports = { runEpisode, createEvaluator, episodeResult, normaliseOptions, compiledOf, resolveArena };
