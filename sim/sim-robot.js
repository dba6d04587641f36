'use strict';
// The simulated robot as the program loop sees it (sim/run-program.js): the language's primitives
// on a world (continuous or grid), plus the loop's lifecycle calls. Made once per world and
// prepared per run, so the evaluator's thousands of episodes make no new closures for it.
const { checkPrimitiveMap, withActByWord } = require('../lang/robot-contract');
const { wordIndex } = require('../lang/primitives');
const { PRESSED } = require('./motion-codes');
const { createDriveTrain } = require('./drive-train');
const { headingSinceStart } = require('./odometer');
const { OBSTACLE, BUMP } = require('./run-program');

const robotByWorld = new WeakMap();
const FORWARD = wordIndex('forward');
const BACKWARD = wordIndex('backward');
const LEFT = wordIndex('left');
const RIGHT = wordIndex('right');
const TURN_AROUND = wordIndex('turn-around');
const FORWARD_UNTIL_BUMP = wordIndex('forward-until-bump');

/** The one robot of `world` (made on first use). */
function simRobotOf(world) {
  let robot = robotByWorld.get(world);
  if (!robot) {
    robot = createSimRobot(world);
    robotByWorld.set(world, robot);
  }
  return robot;
}

function createSimRobot(world) {
  const { profile } = world;
  const turnDefault = world.kind === 'grid' ? 90 : profile.turnAngleDeg;
  const threshold = profile.obstacleThresholdCm;
  const hasFood = world.kind === 'grid' && world.foodTotal > 0;
  // The world's methods, looked up once: the world object has accessors (pose), which makes
  // property lookups slow, and these run every step. None of them uses `this`.
  const {
    drive, driveUntilBump, rotate, distanceCm, bumped, colourAheadMatches, colourName, colourNumber, foodAhead,
    goalReached, foodEaten, foodLeft, randomDraws,
  } = world;
  const driveTrain = createDriveTrain(profile);
  const cmPerPoseUnit = world.kind === 'grid' ? world.arena.cellSize : 1;
  // Per run (prepare):
  let moving = false;
  let startHeading = 0;
  // tacho is a running total the pose does not hold: kept (and the cycle detector, which only
  // compares the pose and the machine, turned off) for the programs that read it.
  let tracksTacho = false;
  let tacho = 0;
  let poses = null;
  let frames = null;

  /** A move of cm: the front bumper's feel at its end is the bump, and ends `moving?`. */
  function move(cm, untilBump) {
    const before = tracksTacho ? world.pose : null;
    const code = untilBump ? driveUntilBump(profile.forwardUntilBumpMaxCm) : drive(cm);
    // What the robot's front bumper feels (its touch sensor, the thesis's bump-data) is both the
    // bump and the end of `moving?`: a robot cannot tell a blocked backward move from a free one.
    const pressed = (code & PRESSED) !== 0;
    moving = !pressed;
    if (tracksTacho) countWheels(before, cm < 0 ? -1 : 1);
    return pressed;
  }

  /** The whole wheel degrees of the distance the move covered (a wall stops the simulated wheels). */
  function countWheels(before, sign) {
    const after = world.pose;
    const cm = Math.hypot(after.x - before.x, after.y - before.y) * cmPerPoseUnit;
    tacho += driveTrain.straightWheelDeg(sign * cm);
  }

  /** A turn by deg (left positive; left out: the default angle), `sign` -1 for a right turn. */
  function turn(deg, sign) {
    moving = false;
    // A variable that holds no number (say a colour name) turns by nothing rather than poisoning the pose.
    const angle = deg === undefined ? turnDefault : Number(deg);
    const degrees = Number.isFinite(angle) ? angle : 0;
    rotate(sign < 0 ? -degrees : degrees);
    return false;
  }

  /** stop, wait, beep, terminate, idle: time passes, nothing moves. */
  function still() {
    moving = false;
    return false;
  }

  function record(step, action, event) {
    poses.push(poseEntry(world.pose));
    if (frames) frames.push(frameOf(world, action, step, event));
  }

  /**
   * Every action by its word (the map's ACT_BY_WORD, lang/robot-contract.js): the loop's one
   * call per step. The map's moves and turns below are this function's cases.
   */
  function act(word, arg) {
    switch (word) {
      case FORWARD: return move(profile.stepLengthCm, false);
      case BACKWARD: return move(-profile.stepLengthCm, false);
      case LEFT: return turn(arg, 1);
      case RIGHT: return turn(arg, -1);
      case TURN_AROUND: return turn(180, 1);
      case FORWARD_UNTIL_BUMP: return move(profile.forwardUntilBumpMaxCm, true);
      default: return still(); // stop, wait, beep, terminate and the machine's idle
    }
  }

  const primitives = withActByWord(checkPrimitiveMap({
    forward: () => act(FORWARD),
    backward: () => act(BACKWARD),
    left: (deg) => act(LEFT, deg),
    right: (deg) => act(RIGHT, deg),
    'turn-around': () => act(TURN_AROUND),
    stop: still,
    'forward-until-bump': () => act(FORWARD_UNTIL_BUMP),
    wait: still,
    beep: still,
    terminate: still,
    'obstacle-ahead?': () => distanceCm() < threshold,
    'bumped?': bumped,
    distance: () => distanceCm(),
    'colour-ahead?': colourAheadMatches,
    colour: colourName,
    'moving?': () => moving,
    heading: () => headingSinceStart(startHeading, world.pose.heading),
    tacho: () => tacho,
    'error?': () => false, // nothing in the simulator can fail the way a Bluetooth link can
    'food-ahead?': foodAhead,
    'goal-reached?': goalReached,
    'colour-number': colourNumber,
  }, 'the simulator'), act);

  return {
    world,
    primitives,
    idle: still,
    /** Before a run: the program decides whether tacho is tracked; trace/path ask for records. */
    prepare(compiled, { trace = false, path = false } = {}) {
      moving = false;
      tacho = 0;
      startHeading = world.pose.heading;
      tracksTacho = compiled.strings.includes('tacho');
      poses = path || trace ? [poseEntry(world.pose)] : null;
      frames = trace ? [] : null;
      this.afterStep = poses ? record : null; // an untraced run skips the call
    },
    /** A move undone because another robot was in the way (sim/arena-robots.js): what the bumper felt. */
    feel(pressed) {
      moving = !pressed;
    },
    /** Whether cycle detection can hold for this run (tacho's running total is not in the state). */
    get cyclesSafe() { return !tracksTacho; },
    get poses() { return poses; },
    get frames() { return frames; },
    visits: world.visits,
    markVisit: world.markVisit,
    finished: hasFood ? () => foodLeft() === 0 : null,
    afterStep: null,
    readPoseKey: world.readPoseKey,
    poseKeyIs: world.poseKeyIs,
    stateFields: 3,
    readState(out, at) {
      out[at] = moving;
      out[at + 1] = foodEaten();
      out[at + 2] = randomDraws();
    },
    /**
     * A copy carries the bits of the step it repeats (their events are equal), and the food
     * eaten is part of the repeating state, so tallying copied frames matches the counters.
     */
    repeatTail(at, period, steps) {
      if (!poses) return;
      for (let s = at + 1; s <= steps; s += 1) {
        const from = s - period;
        poses.push(poses[from]);
        if (frames) frames.push({ ...frames[from - 1], step: s });
      }
    },
  };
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

module.exports = { simRobotOf, createSimRobot };
