'use strict';
// The evolver's fast path for the grid ant: a compiled program in the Santa Fe ant's vocabulary
// (forward, left, right, food-ahead?; ifelse, if, forever, no variables, procedures or random)
// run on a grid world in one loop with the machine's registers, the ant's cell, heading and
// food in locals. It runs the same instructions (lang/machine.js) with the same robot
// (sim-robot.js on grid-world.js) and the same loop (run-program.js: event bits, visits, the
// goal, all food eaten, Brent's cycle detection and its extrapolation), only without a call per
// instruction, action and sensing; tests/sim/grid-ant.test.js holds it to the general path's
// results on thousands of evolved and random programs. Untraced runs only (no path, no frames).
const { OP } = require('../lang/opcodes');
const { wordIndex } = require('../lang/primitives');
const { startScratch, savesStateAfter, extrapolate, runResult, MOVE, TURN, BUMP } = require('./run-program');

const FORWARD = wordIndex('forward');
const LEFT = wordIndex('left');
const RIGHT = wordIndex('right');
const ANT_OP = new Uint8Array(64); // 1 for the instructions this path runs
for (const op of [OP.ACT, OP.IDLE_IF_NONE, OP.MARK, OP.JUMP, OP.SENSE_JUMP_FALSE]) ANT_OP[op] = 1;
const TURNS = { [LEFT]: 1, [RIGHT]: 3 }; // quarter turns anticlockwise (left is a true left)
const IDLE = -1; // an action slot's turn for the machine's idle (nothing moves)

/**
 * The per-action moves of a compiled program in the ant's vocabulary (0: forward; 1 or 3: a
 * quarter turn), or null when the program needs the general path.
 */
function antActions(compiled) {
  const { code, strings, actions } = compiled;
  if (compiled.procedures.length > 0 || compiled.hasState || compiled.usesRandom || compiled.dynamicActions.length > 0) return null;
  for (let i = 0; i < code.length; i += 4) {
    if (ANT_OP[code[i]] !== 1) return null; // undefined past the table
    if (code[i] === OP.SENSE_JUMP_FALSE && strings[code[i + 1]] !== 'food-ahead?') return null;
  }
  const moves = new Int8Array(actions.length);
  for (let k = 0; k < actions.length; k += 1) {
    const { word, arg } = actions[k];
    if (arg !== undefined || (word !== FORWARD && !TURNS[word])) return null;
    moves[k] = word === FORWARD ? 0 : TURNS[word];
  }
  return moves;
}

/**
 * Runs one episode of `compiled` (its antActions `moves`) from the world's current pose and
 * returns runResult's counters, the world left where the ant ended, as the general loop would.
 * @param {object} world a grid world (grid-world.js), reset
 * @param {object} robot its sim robot (the scratch buffers are per robot)
 */
function runAnt(world, robot, compiled, moves, { steps, omega, cycles, observe }) {
  const { ahead, cells, food, wall, goal } = world.antTables;
  const counts = world.visits.counts;
  const finishes = world.foodTotal > 0; // all food eaten ends the run
  const code = compiled.code;
  const marks = new Float64Array(compiled.globalMarks);
  const scratch = startScratch(robot, steps);
  const { events, eventCounts, visitedBits } = scratch;
  const visitCells = scratch.cells;
  let [cell, dir, eaten] = world.antState();
  const foodTotal = world.foodTotal;
  let moving = false;
  let goalReached = cells[cell] === goal;
  let pc = 0;
  let n = 0; // actions so far, idles included (the machine's count)
  let step = 0;
  let used = 0;
  let visitedCount = 0;
  // Brent's cycle detection (run-program.js's savesStateAfter) over the loop's state: pose, machine
  // key (its pc: no variables), the bumper's `moving` and the food eaten (no random draws here).
  let savedAt = 0;
  let saved = false;
  let savedCell = 0;
  let savedDir = 0;
  let savedPc = 0;
  let savedMoving = false;
  let savedEaten = 0;
  while (!goalReached && step < steps) {
    step += 1;
    // The machine's next(): instructions until an action (or a pass's idle).
    let act = IDLE;
    for (;;) {
      const i = pc << 2;
      const op = code[i];
      if (op === 0) { // ACT
        act = code[i + 1];
        pc += 1;
        break;
      } else if (op === 8) { // SENSE_JUMP_FALSE food-ahead?
        const next = ahead[cell * 4 + dir];
        pc = next >= 0 && food[next] === 1 ? pc + 1 : code[i + 2];
      } else if (op === 4) { // JUMP
        pc = code[i + 1];
      } else if (op === 3) { // MARK
        marks[code[i + 1]] = n;
        pc += 1;
      } else { // IDLE_IF_NONE
        pc = code[i + 2];
        if (marks[code[i + 1]] === n) break;
      }
    }
    n += 1;
    let event = 0;
    if (act === IDLE) {
      moving = false;
    } else if (moves[act] === 0) { // forward: one cell, or the front bumper meets a wall
      event = MOVE;
      const next = ahead[cell * 4 + dir];
      if (next < 0 || cells[next] === wall) {
        event |= BUMP;
        moving = false;
      } else {
        cell = next;
        moving = true;
        if (food[next] === 1) {
          food[next] = 0;
          eaten += 1;
        }
      }
    } else {
      event = TURN;
      dir = (dir + moves[act]) & 3;
      moving = false;
    }
    events[step] = event;
    eventCounts[event] += 1;
    counts[cell] += 1;
    visitCells[step] = cell;
    if (counts[cell] === 1) {
      visitedBits[cell >> 5] |= 1 << (cell & 31);
      visitedCount += 1;
    }
    used = step;
    goalReached = cells[cell] === goal;
    if (goalReached || (finishes && eaten === foodTotal)) break;
    if (!cycles) continue;
    const poseRepeats = saved && cell === savedCell && dir === savedDir;
    if (poseRepeats && pc === savedPc && moving === savedMoving && eaten === savedEaten) {
      if (observe) observe.cycle = { at: step, period: step - savedAt };
      extrapolate(scratch, counts, step, step - savedAt, steps);
      used = steps;
      break;
    }
    if (savesStateAfter(step)) {
      saved = true;
      savedAt = step;
      savedCell = cell;
      savedDir = dir;
      savedPc = pc;
      savedMoving = moving;
      savedEaten = eaten;
    }
  }
  world.setAntState(cell, dir, eaten);
  return runResult({ steps, used, goalReached, scratch, counts, visitedCount, stopped: false, omega });
}

module.exports = { antActions, runAnt };
