'use strict';
// The one program loop: a compiled behaviour program, a Robot (lang/robot-contract.js) and a step
// budget in; the counters and fitness inputs out. The simulator, the tethered NXT and the several
// robots of one arena all run it. It is written once, as runSteps: a robot call that answers with
// an object rather than a plain value (a promise: the NXT's moves, its sensor refresh; an intent:
// a move in an arena of several robots) ends the call with that answer, and the driver calls
// again with what it came to; the step goes on where it stopped. The sync driver (runProgram)
// gives the simulator one call that never stops early; the async driver (runProgramAsync) awaits
// each answer; arena-robots.js steps several runs in lockstep.
//
// Lifecycle calls a robot offers besides its primitive map:
//   idle()                  the machine's idle step: time passes (required; may answer a promise)
// and, optionally:
//   begin()                 before step 1
//   interrupted()           before each step: true ends the run as stopped (the NXT's Stop button)
//   afterStep(step, action, event)   after each action (the sim's trace, the NXT's sensor refresh)
//   finished()              true ends the run early (a grid arena's food all eaten)
//   visits {counts}, markVisit()     the heatmap: the cell the robot is on after each step
//   readPoseKey(out), poseKeyIs(key), readState(out, at)   the robot's part of the cycle
//                           detector's state: its pose key written into out[0..2] or compared
//                           with key[0..2] (each step compares; only a save writes)
//   repeatTail(at, period, steps)    the tail was extrapolated: repeat recorded per-step data
// The loop performs every action with one call, act(word, arg): the map's own when it carries one
// (ACT_BY_WORD, lang/robot-contract.js: the simulator's), else one made over its entries and idle.
// Per step nothing is allocated: the buffers come per robot from a WeakMap, as the evaluator
// makes thousands of episodes on one robot.
const { createMachine } = require('../lang/machine');
const { PRIMITIVES, wordIndex } = require('../lang/primitives');
const { ACT_BY_WORD } = require('../lang/robot-contract');
const { createRng } = require('./rng');
const { mazeFitness, codelengthOfFirst } = require('./metrics');

// Per-step event bits, recorded so a periodic tail can be extrapolated exactly.
const MOVE = 1;
const TURN = 2;
const OBSTACLE = 4;
const BUMP = 8;
const EVENT_KINDS = 16; // every combination of the four bits
const PROGRAM_SEED_SALT = 0x5bd1e995; // the program's `random` draws from its own stream
const LOOP_STATE_FIELDS = 5; // pose key (3), machine key, program's random draws; the robot's follow
const TERMINATE = wordIndex('terminate');
const PRIMITIVE_NAMES = new Set(PRIMITIVES.map((p) => p.name));
const COUNTER_BITS = { moves: MOVE, turns: TURN };
// The event bit each action sets, by its word (its `counts` field in lang/primitives.js); idle sets none.
const ACTION_BITS = Uint8Array.from([...PRIMITIVES, {}], (p) => (p.counts ? COUNTER_BITS[p.counts] : 0));

const scratchByRobot = new WeakMap();
const actionsByRobot = new WeakMap();

/** A robot's act(word, arg): its map's own (ACT_BY_WORD), or one over its map's actions and its idle at IDLE_WORD. */
function actOf(robot) {
  if (typeof robot.primitives[ACT_BY_WORD] === 'function') return robot.primitives[ACT_BY_WORD];
  let act = actionsByRobot.get(robot);
  if (!act) {
    const list = PRIMITIVES.map((p) => (p.action ? robot.primitives[p.name] : null));
    list.push(robot.idle);
    act = (word, arg) => list[word](arg);
    actionsByRobot.set(robot, act);
  }
  return act;
}

function scratchFor(robot, steps) {
  let scratch = scratchByRobot.get(robot);
  if (!scratch || scratch.cells.length < steps + 1) {
    const cellCount = robot.visits ? robot.visits.counts.length : 0;
    scratch = {
      cells: new Int32Array(steps + 1),
      events: new Uint8Array(steps + 1),
      // The cells visited so far, one bit each: read in cell order at the end, no sort needed.
      visitedBits: new Uint32Array(Math.ceil(cellCount / 32)),
      visitCounts: new Uint32Array(steps + 1),
      eventCounts: new Uint32Array(EVENT_KINDS), // steps run one by one, by their event bits
      totals: new Float64Array(4), // moves, turns, obstacles, bumps: tallied from the events at the end
    };
    scratchByRobot.set(robot, scratch);
  }
  return scratch;
}

/**
 * The robot's scratch buffers, cleared for a new run (entries 1..steps of cells and events are
 * written before read). sim/grid-ant.js records its steps in them as runSteps does.
 */
function startScratch(robot, steps) {
  const scratch = scratchFor(robot, steps);
  scratch.totals.fill(0);
  scratch.eventCounts.fill(0);
  scratch.visitedBits.fill(0);
  return scratch;
}

function sameRest(p, q, fields) {
  for (let i = 3; i < fields; i += 1) if (p[i] !== q[i]) return false;
  return true;
}

function tally(totals, event, times) {
  if (event & MOVE) totals[0] += times;
  if (event & TURN) totals[1] += times;
  if (event & OBSTACLE) totals[2] += times;
  if (event & BUMP) totals[3] += times;
}

/**
 * The state after `at` equals the state `period` steps earlier: the rest repeats the last
 * period exactly. Each of its steps recurs `full` or `full + 1` times (the first `rest` of
 * them once more), which the counters and visits take in one multiplication each.
 */
function extrapolate({ cells, events, totals }, counts, at, period, steps) {
  const remaining = steps - at;
  const full = Math.floor(remaining / period);
  const rest = remaining % period;
  for (let k = 0; k < period; k += 1) {
    const s = at - period + 1 + k;
    const times = full + (k < rest ? 1 : 0);
    if (counts !== null) counts[cells[s]] += times;
    tally(totals, events[s], times);
  }
}

/**
 * Brent's cycle detection, as both step loops run it (runSteps and sim/grid-ant.js): after each
 * step the state is compared with the one saved last, and saved anew after steps 1, 3, 7, 15, …
 * (2^k − 1: the saved state's age doubles each time), so a periodic tail is found within a few
 * periods of its start, whatever its period; when the state repeats, the period is the steps since
 * that save.
 */
function savesStateAfter(step) {
  return (step & (step + 1)) === 0;
}

/** An answer still to come: a promise (the NXT), or a move the arena performs with others' (arena-robots.js). */
function isPending(value) {
  return value !== null && typeof value === 'object';
}

// Where a step resumes after a robot's answer came (runSteps' `phase`).
const ACT = 0; // the step's start: the next action
const RECORD = 1; // the action's answer (bumped) came: the step's event bits, visit and afterStep
const CLOSE = 2; // afterStep is done: goal, terminate and cycle checks

/**
 * A run of the loop (see the header): its state between runSteps calls. The counters live in
 * the scratch buffers; the registers of the step loop are parked here while a robot's answer
 * is awaited, as the machine parks its own.
 * @param compiled  lang.compile output
 * @param robot     a Robot
 * @param {{steps:number, seed:number, omega?:number, cycles?:boolean, observe?:object}} budget
 *   cycles: detect a periodic tail and extrapolate it (the robot must offer readPoseKey, poseKeyIs and
 *   readState; results are identical either way); observe receives {cycle: {at, period}}
 */
function createRun(compiled, robot, { steps, seed, omega = 1, cycles = false, observe }) {
  const primitives = robot.primitives;
  const programRng = createRng((seed ^ PROGRAM_SEED_SALT) >>> 0);
  const obstacleAhead = primitives['obstacle-ahead?'];
  const run = {
    robot, steps, omega, observe, programRng,
    machine: null,
    act: actOf(robot),
    atGoal: primitives['goal-reached?'],
    detectCycles: cycles && typeof robot.readPoseKey === 'function' && typeof robot.poseKeyIs === 'function',
    stateFields: 0,
    obstacleSeen: false, // `obstaclesDetected` counts the steps in which the program saw an obstacle ahead
    begun: false,
    done: false,
    phase: ACT,
    scratch: null,
    counts: null,
    visitedCount: 0, // distinct cells visited (their bits in scratch.visitedBits)
    goalReached: false,
    stopped: false,
    step: 0, // the step running
    used: 0, // steps the run took
    action: null,
    // Brent's cycle detection (savesStateAfter): the state saved last, after step savedAt.
    savedAt: 0,
    current: null,
    saved: null,
  };
  function senseObstacle() {
    const seen = obstacleAhead();
    if (seen) run.obstacleSeen = true;
    return seen;
  }
  function sense(name, arg) {
    return name === 'obstacle-ahead?' ? senseObstacle() : primitives[name](arg);
  }
  const reporterOf = (name) => (name === 'obstacle-ahead?' ? senseObstacle : PRIMITIVE_NAMES.has(name) ? primitives[name] : undefined);
  run.machine = createMachine(compiled, { sense, reporterOf, random: programRng.next });
  run.stateFields = run.detectCycles ? LOOP_STATE_FIELDS + robot.stateFields : 0;
  run.current = new Array(run.stateFields);
  return run;
}

// Everything the future depends on; random draws are counted, so a cycle never spans one.
// The pose (out[0..2]) is read every step; the rest only when the pose alone cannot tell.
function readRest(run, out) {
  out[3] = run.machine.stateKey();
  out[4] = run.programRng.draws();
  run.robot.readState(out, LOOP_STATE_FIELDS);
}

/**
 * The step loop: runs steps until the run is over (answers undefined) or a robot call answers
 * with something still to come (answers it: a promise, an arena intent); the driver then calls
 * again with that answer once it came, and the step goes on where it stopped. A plain function
 * with its registers in locals, not a generator: this is the loop the evaluator runs thousands
 * of times a second, and a generator's resumable frame made every step slower.
 */
function runSteps(run, answer) {
  const { robot, machine, act, atGoal, detectCycles, stateFields, steps } = run;
  const { afterStep, finished, interrupted, markVisit, readPoseKey, poseKeyIs } = robot;
  if (!run.begun) {
    run.begun = true;
    const begun = robot.begin ? robot.begin() : undefined;
    if (isPending(begun)) return begun;
  }
  if (run.scratch === null) {
    run.scratch = startScratch(robot, steps);
    run.counts = robot.visits ? robot.visits.counts : null;
    run.goalReached = Boolean(atGoal());
  }
  const { scratch, counts } = run;
  const { cells, events, eventCounts, visitedBits } = scratch;
  let { phase, step, action, visitedCount, goalReached, savedAt, current, saved } = run;
  let pending;
  for (;;) {
    if (phase === ACT) {
      if (goalReached || step >= steps) break;
      if (interrupted && interrupted()) {
        run.stopped = true;
        break;
      }
      step += 1;
      run.obstacleSeen = false;
      action = machine.next();
      answer = act(action.word, action.arg);
      phase = RECORD;
      if (isPending(answer)) {
        pending = answer;
        break;
      }
    }
    if (phase === RECORD) {
      let event = ACTION_BITS[action.word];
      if (answer === true) event |= BUMP;
      if (run.obstacleSeen) event |= OBSTACLE;
      events[step] = event;
      eventCounts[event] += 1;
      if (counts !== null) {
        const cell = markVisit();
        cells[step] = cell;
        if (counts[cell] === 1) {
          visitedBits[cell >> 5] |= 1 << (cell & 31);
          visitedCount += 1;
        }
      }
      phase = CLOSE;
      if (afterStep) {
        const after = afterStep(step, action, event);
        if (isPending(after)) {
          pending = after;
          break;
        }
      }
    }
    // phase CLOSE
    phase = ACT;
    run.used = step;
    goalReached = Boolean(atGoal());
    if (goalReached || action.word === TERMINATE || (finished && finished())) break;
    if (!detectCycles) continue;
    // A wandering robot rarely returns to the saved pose: most steps stop at the pose test.
    const poseRepeats = saved !== null && poseKeyIs(saved);
    if (poseRepeats) {
      readPoseKey(current);
      readRest(run, current);
      if (sameRest(current, saved, stateFields)) {
        const period = step - savedAt;
        if (run.observe) run.observe.cycle = { at: step, period };
        extrapolate(scratch, counts, step, period, steps);
        if (robot.repeatTail) robot.repeatTail(step, period, steps);
        run.used = steps;
        break;
      }
    }
    if (savesStateAfter(step)) {
      if (!poseRepeats) {
        readPoseKey(current);
        readRest(run, current);
      }
      const spare = saved || new Array(stateFields);
      saved = current;
      current = spare;
      savedAt = step;
    }
  }
  // Parked until the next call (as the machine parks its registers).
  run.phase = phase;
  run.step = step;
  run.action = action;
  run.visitedCount = visitedCount;
  run.goalReached = goalReached;
  run.savedAt = savedAt;
  run.current = current;
  run.saved = saved;
  if (pending !== undefined) return pending;
  run.done = true;
  return undefined;
}

/** The run's counters and fitness inputs, once runSteps is done. */
function runResult(run) {
  const { steps, used, goalReached, scratch, counts, visitedCount } = run;
  const { totals, eventCounts, visitedBits, visitCounts } = scratch;
  for (let event = 0; event < EVENT_KINDS; event += 1) if (eventCounts[event] > 0) tally(totals, event, eventCounts[event]);
  const [moves, turns, obstacles, bumps] = totals;
  const result = {
    goalReached,
    steps: used,
    maxSteps: steps, // the budget M_s, so a reader of the result can recompute eq. 4.2
    moves,
    turns,
    obstaclesDetected: obstacles,
    bumps,
    stopped: run.stopped,
    maze: mazeFitness({ maxSteps: steps, steps: used, obstaclesDetected: obstacles, goalReached, turns }),
    codelength: null,
  };
  if (counts !== null) {
    // The codelength over the visited cells in cell order: the same sum codelength(counts) makes.
    let k = 0;
    for (let w = 0; w < visitedBits.length; w += 1) {
      let bits = visitedBits[w];
      while (bits !== 0) {
        const low = bits & -bits;
        visitCounts[k++] = counts[(w << 5) + 31 - Math.clz32(low)];
        bits ^= low;
      }
    }
    result.codelength = codelengthOfFirst(visitCounts, visitedCount, counts.length, run.omega, true);
  }
  return result;
}

/** Runs the loop on a synchronous robot (the simulator): one call, no promise anywhere. */
function runProgram(compiled, robot, budget) {
  const run = createRun(compiled, robot, budget);
  if (runSteps(run) !== undefined) {
    throw new Error('runProgram: the robot answered with a promise; an asynchronous robot runs with runProgramAsync');
  }
  return runResult(run);
}

/** Runs the same loop on an asynchronous robot (the NXT): each promise it answers with is awaited. */
async function runProgramAsync(compiled, robot, budget) {
  const run = createRun(compiled, robot, budget);
  let pending = runSteps(run);
  while (pending !== undefined) pending = runSteps(run, await pending);
  return runResult(run);
}

module.exports = { runProgram, runProgramAsync, actOf, createRun, runSteps, runResult, startScratch, savesStateAfter, extrapolate, MOVE, TURN, OBSTACLE, BUMP };
