'use strict';
// The episode runner: one program, one arena, one robot profile, a step budget and a seed in;
// the counters, scores, visit counts and path out (the CLI contract of `evobot run`). The same
// loop serves the CLI, the evolver's workers and the app, whose animation replays its frames.
// No DOM, no Node built-ins, no wall clock: the same inputs give the same result everywhere.
const lang = require('../lang');
const { createWorld } = require('./world');
const { makeProfile } = require('./profile');
const { createRng } = require('./rng');
const { mazeFitness, codelength } = require('./metrics');
const { getArena } = require('./arenas');

// Per-step event bits, recorded so a periodic tail can be extrapolated exactly.
const MOVE = 1;
const TURN = 2;
const OBSTACLE = 4;
const BUMP = 8;
const PROGRAM_SEED_SALT = 0x5bd1e995; // the program's `random` draws from its own stream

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
function simulate(world, compiled, { steps, seed, omega, trace, path: wantPath, cycles, observe }) {
  const { profile } = world;
  const turnDefault = world.kind === 'grid' ? 90 : profile.turnAngleDeg;
  const threshold = profile.obstacleThresholdCm;
  const programRng = createRng((seed ^ PROGRAM_SEED_SALT) >>> 0);
  const hasFood = world.kind === 'grid' && world.foodTotal > 0;
  let obstacleSeen = false;
  let moving = false;

  function sense(name, arg) {
    switch (name) {
      case 'obstacle-ahead?': {
        const seen = world.distanceCm() < threshold;
        if (seen) obstacleSeen = true;
        return seen;
      }
      case 'distance': return world.distanceCm();
      case 'bumped?': return world.bumped();
      case 'colour-ahead?': return world.colourAheadMatches(arg);
      case 'colour': return world.colourName();
      case 'moving?': return moving;
      case 'food-ahead?': return world.foodAhead();
      case 'goal-reached?': return world.goalReached();
      default: throw new Error(`the simulator has no sensor '${name}'`);
    }
  }
  const machine = lang.createMachine(compiled, { sense, random: programRng.next });

  const cells = new Int32Array(steps + 1);
  const events = new Uint8Array(steps + 1);
  const poses = wantPath || trace ? [poseEntry(world.pose)] : null;
  const frames = trace ? [] : null;
  let moves = 0;
  let turns = 0;
  let obstacles = 0;
  let bumps = 0;
  let goalReached = world.goalReached();
  let used = 0;
  // Brent's cycle detection: compare each state with a saved one, re-saving at powers of two.
  let power = 1;
  let lambda = 0;
  let saved = null;

  function perform(action) {
    const name = action.name;
    if (name === 'forward' || name === 'backward' || name === 'forward-until-bump') {
      const result = name === 'forward-until-bump'
        ? world.advanceUntilBump(profile.forwardUntilBumpMaxCm)
        : world.advance(name === 'forward' ? profile.stepLengthCm : -profile.stepLengthCm);
      moving = result.moved !== 0;
      return MOVE | (result.bumped ? BUMP : 0);
    }
    moving = false;
    if (name === 'left' || name === 'right' || name === 'turn-around') {
      const angle = name === 'turn-around' ? 180 : action.arg === undefined ? turnDefault : Number(action.arg);
      world.rotate(name === 'right' ? -angle : angle);
      return TURN;
    }
    return 0; // stop, wait, beep, idle: time passes, nothing moves
  }

  function stateOf() {
    const [a, b, c] = world.poseKey();
    return [a, b, c, machine.stateKey(), moving, world.foodEaten(), world.randomDraws(), programRng.draws()];
  }

  function sameState(p, q) {
    for (let i = 0; i < p.length; i += 1) if (p[i] !== q[i]) return false;
    return true;
  }

  let step = 1;
  for (; step <= steps && !goalReached; step += 1) {
    obstacleSeen = false;
    const action = machine.next();
    let event = perform(action);
    if (obstacleSeen) event |= OBSTACLE;
    events[step] = event;
    cells[step] = world.markVisit();
    if (poses) poses.push(poseEntry(world.pose));
    if (frames) frames.push(frameOf(world, action, step, event));
    used = step;
    goalReached = world.goalReached();
    if (goalReached || (hasFood && world.foodLeft() === 0)) break;
    if (!cycles) continue;
    const state = stateOf();
    if (saved !== null && sameState(state, saved)) {
      extrapolate(step, lambda + 1);
      used = steps;
      break;
    }
    lambda += 1;
    if (saved === null || lambda === power) {
      saved = state;
      power *= 2;
      lambda = 0;
    }
  }

  /** The state after `at` equals the state `period` steps earlier: the rest repeats exactly. */
  function extrapolate(at, period) {
    if (observe) observe.cycle = { at, period };
    for (let s = at + 1; s <= steps; s += 1) {
      const from = s - period;
      events[s] = events[from];
      cells[s] = cells[from];
      world.visits.counts[cells[s]] += 1;
      if (poses) poses.push(poses[from]);
      if (frames) frames.push({ ...frames[from - 1], step: s });
    }
  }

  for (let s = 1; s <= used; s += 1) {
    const e = events[s];
    if (e & MOVE) moves += 1;
    if (e & TURN) turns += 1;
    if (e & OBSTACLE) obstacles += 1;
    if (e & BUMP) bumps += 1;
  }
  const counts = world.visits.counts;
  const result = {
    goalReached,
    steps: used,
    moves,
    turns,
    obstaclesDetected: obstacles,
    bumps,
    foodEaten: world.foodEaten(),
    fitness: {
      maze: mazeFitness({ maxSteps: steps, steps: used, obstaclesDetected: obstacles, goalReached, turns }),
      codelength: codelength(counts, { omega }),
      omega,
    },
    visits: { width: world.visits.width, height: world.visits.height, counts: wantPath ? Array.from(counts) : counts.slice() },
  };
  if (poses && wantPath) result.path = poses;
  if (frames) result.frames = frames;
  return result;
}

function poseEntry({ x, y, heading }) {
  return [x, y, heading];
}

function frameOf(world, action, step, event) {
  const pose = world.pose;
  const snapshot = world.sense();
  return {
    x: pose.x,
    y: pose.y,
    heading: pose.heading,
    action: action.name,
    nodeId: action.node && action.node.id !== undefined ? action.node.id : null,
    loc: action.node && action.node.loc ? action.node.loc : null,
    distanceCm: snapshot.distanceCm,
    colour: snapshot.colour,
    bump: (event & BUMP) !== 0,
    goalReached: snapshot.goalReached,
    step,
  };
}

function normaliseOptions({ steps = 300, seed = 0, omega = 1 }) {
  if (!Number.isInteger(steps) || steps < 0) throw new RangeError(`steps must be a whole number >= 0, got ${steps}`);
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
 * @returns {(program) => object}
 */
function createEvaluator({ arena, profile = makeProfile(), cycleDetection = true, observe, ...rest }) {
  const { steps, seed, omega } = normaliseOptions(rest);
  const world = createWorld(resolveArena(arena), profile, { seed });
  return function evaluate(program) {
    world.reset({ seed });
    if (observe) delete observe.cycle;
    return simulate(world, compiledOf(program), { steps, seed, omega, trace: false, path: false, cycles: cycleDetection, observe });
  };
}

module.exports = { runEpisode, createEvaluator };
