'use strict';
// The episode runner: one program, one arena, one robot profile, a step budget and a seed in;
// the counters, scores, visit counts and path out (the CLI contract of `evobot run`). The same
// loop serves the CLI, the evolver's workers and the app, whose animation replays its frames.
// No DOM, no Node built-ins, no wall clock: the same inputs give the same result everywhere.
const lang = require('../lang');
const { createWorld } = require('./world');
const { makeProfile } = require('./profile');
const { createRng } = require('./rng');
const { mazeFitness, codelengthOfNonZero } = require('./metrics');
const { PRESSED } = require('./motion-codes');
const { getArena } = require('./arenas');
const { createDriveTrain } = require('./drive-train');
const { headingSinceStart } = require('./odometer');
const { MAX_STEPS } = require('./limits');

// Per-step event bits, recorded so a periodic tail can be extrapolated exactly.
const MOVE = 1;
const TURN = 2;
const OBSTACLE = 4;
const BUMP = 8;
const STATE_FIELDS = 7; // pose (3), machine key, moving, food eaten, random draws
const PROGRAM_SEED_SALT = 0x5bd1e995; // the program's `random` draws from its own stream

// Per-step buffers, kept per world so the evaluator's thousands of episodes do not reallocate them.
const scratchByWorld = new WeakMap();

function scratchFor(world, steps) {
  let scratch = scratchByWorld.get(world);
  if (!scratch || scratch.cells.length < steps + 1) {
    scratch = {
      cells: new Int32Array(steps + 1),
      events: new Uint8Array(steps + 1),
      visited: new Int32Array(steps + 1),
      visitCounts: new Uint32Array(steps + 1),
    };
    scratchByWorld.set(world, scratch);
  }
  return scratch;
}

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
  // The world's methods, looked up once: the world object has accessors (pose), which makes
  // property lookups slow, and these run every step. None of them uses `this`.
  const {
    drive, driveUntilBump, rotate, distanceCm, bumped, colourAheadMatches, colourName, foodAhead,
    goalReached: atGoal, readPoseKey, foodEaten, foodLeft, randomDraws, markVisit,
  } = world;
  let obstacleSeen = false;
  let moving = false;
  const startHeading = world.pose.heading;
  // tacho is a running total the pose does not hold: kept (and the cycle detector, which only
  // compares the pose and the machine, turned off) for the programs that read it.
  const tracksTacho = compiled.strings.includes('tacho');
  const driveTrain = tracksTacho ? createDriveTrain(profile) : null;
  const cmPerPoseUnit = world.kind === 'grid' ? world.arena.cellSize : 1;
  let tacho = 0;

  function sense(name, arg) {
    switch (name) {
      case 'obstacle-ahead?': {
        const seen = distanceCm() < threshold;
        if (seen) obstacleSeen = true;
        return seen;
      }
      case 'distance': return distanceCm();
      case 'bumped?': return bumped();
      case 'colour-ahead?': return colourAheadMatches(arg);
      case 'colour': return colourName();
      case 'moving?': return moving;
      case 'food-ahead?': return foodAhead();
      case 'goal-reached?': return atGoal();
      case 'heading': return headingSinceStart(startHeading, world.pose.heading);
      case 'tacho': return tacho;
      case 'error?': return false; // nothing in the simulator can fail the way a Bluetooth link can
      default: throw new Error(`the simulator has no sensor '${name}'`);
    }
  }
  const machine = lang.createMachine(compiled, { sense, random: programRng.next });

  const { cells, events, visited, visitCounts } = scratchFor(world, steps); // entries 1..steps are written before read
  const poses = wantPath || trace ? [poseEntry(world.pose)] : null;
  const frames = trace ? [] : null;
  let moves = 0;
  let turns = 0;
  let obstacles = 0;
  let bumps = 0;
  let goalReached = atGoal();
  let used = 0; // steps the episode took
  let simulated = -1; // steps simulated one by one (the rest extrapolated); -1: all of them
  // Brent's cycle detection: compare each state with a saved one, re-saving at powers of two.
  let power = 1;
  let lambda = 0;
  let current = new Array(STATE_FIELDS);
  let saved = null;
  const counts = world.visits.counts;
  let visitedCount = 0; // visited[0 .. visitedCount): distinct cells, in first-visit order

  function perform(action) {
    const name = action.name;
    if (name === 'forward' || name === 'backward' || name === 'forward-until-bump') {
      const before = tracksTacho ? world.pose : null;
      const code = name === 'forward-until-bump'
        ? driveUntilBump(profile.forwardUntilBumpMaxCm)
        : drive(name === 'forward' ? profile.stepLengthCm : -profile.stepLengthCm);
      // What the robot's front bumper feels (its touch sensor, the thesis's bump-data) is both the
      // bump and the end of `moving?`: a robot cannot tell a blocked backward move from a free one.
      const pressed = (code & PRESSED) !== 0;
      moving = !pressed;
      if (tracksTacho) countWheels(before, name === 'backward' ? -1 : 1);
      return MOVE | (pressed ? BUMP : 0);
    }
    moving = false;
    if (name === 'left' || name === 'right' || name === 'turn-around') {
      const angle = name === 'turn-around' ? 180 : action.arg === undefined ? turnDefault : Number(action.arg);
      // A variable that holds no number (say a colour name) turns by nothing rather than poisoning the pose.
      const turn = Number.isFinite(angle) ? angle : 0;
      rotate(name === 'right' ? -turn : turn);
      return TURN;
    }
    return 0; // stop, wait, beep, terminate, idle: time passes, nothing moves
  }

  /** The whole wheel degrees of the distance the move covered (a wall stops the simulated wheels). */
  function countWheels(before, sign) {
    const after = world.pose;
    const cm = Math.hypot(after.x - before.x, after.y - before.y) * cmPerPoseUnit;
    tacho += driveTrain.straightWheelDeg(sign * cm);
  }

  // Everything the future depends on; random draws are counted, so a cycle never spans one.
  // The pose (out[0..2]) is read every step; the rest only when the pose alone cannot tell.
  function readRest(out) {
    out[3] = machine.stateKey();
    out[4] = moving;
    out[5] = foodEaten();
    out[6] = randomDraws() + programRng.draws();
  }

  function samePose(p, q) {
    return p[0] === q[0] && p[1] === q[1] && p[2] === q[2];
  }

  function sameRest(p, q) {
    for (let i = 3; i < STATE_FIELDS; i += 1) if (p[i] !== q[i]) return false;
    return true;
  }

  let step = 1;
  for (; step <= steps && !goalReached; step += 1) {
    obstacleSeen = false;
    const action = machine.next();
    let event = perform(action);
    if (obstacleSeen) event |= OBSTACLE;
    events[step] = event;
    const cell = markVisit();
    cells[step] = cell;
    if (counts[cell] === 1) visited[visitedCount++] = cell;
    if (poses) poses.push(poseEntry(world.pose));
    if (frames) frames.push(frameOf(world, action, step, event));
    used = step;
    goalReached = atGoal();
    if (goalReached || (hasFood && foodLeft() === 0) || action.name === 'terminate') break;
    if (!cycles || tracksTacho) continue;
    readPoseKey(current);
    // A wandering robot rarely returns to the saved pose: most steps stop at the pose test.
    const poseRepeats = saved !== null && samePose(current, saved);
    if (poseRepeats) readRest(current);
    if (poseRepeats && sameRest(current, saved)) {
      simulated = step;
      extrapolate(step, lambda + 1);
      used = steps;
      break;
    }
    lambda += 1;
    if (saved === null || lambda === power) {
      if (!poseRepeats) readRest(current);
      const spare = saved || new Array(STATE_FIELDS);
      saved = current;
      current = spare;
      power *= 2;
      lambda = 0;
    }
  }

  /**
   * The state after `at` equals the state `period` steps earlier: the rest repeats the last
   * period exactly. Each of its steps recurs `full` or `full + 1` times (the first `rest` of
   * them once more), which the counters and visits take in one multiplication each.
   */
  function extrapolate(at, period) {
    if (observe) observe.cycle = { at, period };
    const remaining = steps - at;
    const full = Math.floor(remaining / period);
    const rest = remaining % period;
    for (let k = 0; k < period; k += 1) {
      const s = at - period + 1 + k;
      const times = full + (k < rest ? 1 : 0);
      counts[cells[s]] += times;
      tally(events[s], times);
    }
    if (!poses && !frames) return;
    // A copy carries the bits of the step it repeats (their events are equal), and the food
    // eaten is part of the repeating state, so tallying copied frames matches the counters.
    for (let s = at + 1; s <= steps; s += 1) {
      const from = s - period;
      if (poses) poses.push(poses[from]);
      if (frames) frames.push({ ...frames[from - 1], step: s });
    }
  }

  function tally(event, times) {
    if (event & MOVE) moves += times;
    if (event & TURN) turns += times;
    if (event & OBSTACLE) obstacles += times;
    if (event & BUMP) bumps += times;
  }

  if (simulated < 0) simulated = used;
  for (let s = 1; s <= simulated; s += 1) tally(events[s], 1);
  // The codelength over the visited cells in cell order: the same sum codelength(counts) makes.
  visited.subarray(0, visitedCount).sort(); // in place: fine, done with it
  for (let k = 0; k < visitedCount; k += 1) visitCounts[k] = counts[visited[k]];
  const nonZero = visitCounts.subarray(0, visitedCount);
  const result = {
    goalReached,
    steps: used,
    maxSteps: steps, // the budget M_s, so a reader of the result can recompute eq. 4.2
    moves,
    turns,
    obstaclesDetected: obstacles,
    bumps,
    foodEaten: foodEaten(),
    fitness: {
      maze: mazeFitness({ maxSteps: steps, steps: used, obstaclesDetected: obstacles, goalReached, turns }),
      codelength: codelengthOfNonZero(nonZero, counts.length, { omega }),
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

/**
 * What the replay shows after one step. Together the frames carry every counter of the result:
 * moves and turns by action name, and the step's own bits (obstacle, bump), so a replay can
 * count them live; grid worlds add the food eaten so far (continuous worlds have none).
 */
function frameOf(world, action, step, event) {
  const pose = world.pose;
  const snapshot = world.sense({ exact: true }); // ground truth: tracing must not draw noise
  const frame = {
    x: pose.x,
    y: pose.y,
    heading: pose.heading,
    action: action.name,
    nodeId: action.node && action.node.id !== undefined ? action.node.id : null,
    loc: action.node && action.node.loc ? action.node.loc : null,
    distanceCm: snapshot.distanceCm,
    colour: snapshot.colour,
    obstacle: (event & OBSTACLE) !== 0,
    bump: (event & BUMP) !== 0,
    goalReached: snapshot.goalReached,
    step,
  };
  if (world.kind === 'grid') frame.foodEaten = world.foodEaten();
  return frame;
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
