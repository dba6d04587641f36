'use strict';
// NxtRobot: the Robot interface on a tethered NXT with the stock firmware. The same program loop
// that drives the simulator drives the brick: each action becomes direct commands (tacho-
// limited synchronised moves, spins by angle from the robot profile), the sensors are refreshed
// between actions, and the pose comes from RotationCount odometry. Pure: runs in Node and the app.
const lang = require('../lang');
const { makeProfile } = require('../sim/profile');
const { createColourClassifier } = require('../sim/colour-sensor');
const { approximateRgb } = require('../lang/approximate-rgb');
const { runProgramAsync, BUMP } = require('../sim/run-program');
const { checkPrimitiveMap } = require('../lang/robot-contract');
const { createDriveTrain, MILLI } = require('../sim/drive-train');
const { headingSinceStart, meanWheelDeg } = require('../sim/odometer');
const { OutputPort, SensorType, SensorMode, Property } = require('./constants');
const { createWheelMoves, COAST_ALL } = require('./wheel-moves');
const sensors = require('./sensors');
const { createOdometry } = require('./odometry');
const { createEmitter } = require('./emitter');
const { NxtLinkError, closedError } = require('./errors');

const GOAL_MARKER_PORT = 1; // S2: the emulator's goal marker (docs/nxt.md)

/** A reporter's answer, marked with the sensor it needs read after each step. */
function reads(sensor, answer) {
  return Object.assign(answer, { reads: sensor });
}

function sensorsUsed(node, found = new Set()) {
  if (Array.isArray(node)) node.forEach((n) => sensorsUsed(n, found));
  else if (node && typeof node === 'object') {
    if (node.type === 'Sensor') found.add(node.name);
    Object.values(node).forEach((v) => sensorsUsed(v, found));
  }
  return found;
}

/**
 * @param {object} link from createLink
 * @param {object} [options]
 * @param {object} [options.profile] robot profile (sim/profile.js)
 * @param {'marker'|'colour'|'none'} [options.goal] how `goal-reached?` is sensed: the emulator's S2 goal marker,
 *   the colour sensor seeing `goalColour`, or never
 * @param {string} [options.goalColour] arena colour name of the goal region (goal: 'colour')
 * @param {number} [options.pollMs] pause between two status polls while a move runs
 * @param {number} [options.keepAliveMs] KEEPALIVE period (the brick sleeps otherwise, §6)
 * @param {number} [options.batteryLowMv] below this, a 'battery' event carries low: true
 */
function createNxtRobot(link, options = {}) {
  const {
    profile = makeProfile(), goal = 'marker', goalColour = 'yellow', pollMs = 10, keepAliveMs = 30000,
    batteryLowMv = 6500,
  } = options;
  const events = createEmitter();
  const clock = link.clock;
  // A brick that stops answering mid-move would drive on: the link keeps telling it to coast.
  if (link.setLastWords) link.setLastWords([['setOutputState', COAST_ALL]]);
  const classifier = createColourClassifier(profile);
  const port = (name) => {
    const p = OutputPort[profile.ports[name]];
    if (p === undefined) throw new NxtLinkError(`profile port ${name} = '${profile.ports[name]}' is not A, B or C`, 'BAD_PORT');
    return p;
  };
  const left = port('leftMotor');
  const right = port('rightMotor');
  const touch = sensors.inputPort(profile.ports.touch);
  const colour = sensors.inputPort(profile.ports.colour);
  const sonar = sensors.inputPort(profile.ports.ultrasonic);
  // Whole wheel degrees per move and turn, as the simulator moves (sim/drive-train.js, §7.2: N = θ·W/D).
  const driveTrain = createDriveTrain(profile);
  const odometry = createOdometry(profile, options.startPose);
  const errors = [];
  let errorsReported = 0; // ever, so a run can tell an error since its start (`error?`) after get-errors popped it
  let turnMilli = 0; // the cumulative intended turn since the start (milli-degrees, as the simulator's heading)
  let moving = false;
  let running = false; // a program is playing
  let monitorTimer = null;
  let stopRequested = false;
  let keepAliveTimer = null;
  let closed = null; // why the link closed, once it has

  function report(err) {
    errorsReported += 1;
    errors.push(err.message);
    events.emit('error', err);
  }

  link.on('closed', (why) => {
    closed = why || 'closed';
    clock.clearInterval(keepAliveTimer);
    clock.clearInterval(monitorTimer);
    moving = false;
    events.emit('disconnected', { reason: why });
  });

  async function battery() {
    const { millivolts } = await link.call('getBatteryLevel');
    const status = { millivolts, low: millivolts < batteryLowMv };
    events.emit('battery', status);
    return status;
  }

  async function keepAlive() {
    try {
      await link.call('keepAlive');
      await battery();
    } catch (err) {
      report(err);
    }
  }

  /** Configures the sensors as the profile wires them and starts the keep-alive (call once). */
  async function start() {
    await sensors.configureInput(link, touch, SensorType.SWITCH, SensorMode.BOOLEAN);
    if (goal === 'marker') await sensors.configureInput(link, GOAL_MARKER_PORT, SensorType.SWITCH, SensorMode.BOOLEAN);
    await sensors.configureInput(link, colour, SensorType.COLOR_FULL, SensorMode.RAW);
    await sensors.startUltrasonic(link, sonar);
    await link.call('keepAlive');
    await wheels.read();
    keepAliveTimer = clock.setInterval(keepAlive, keepAliveMs, { unref: true });
    const b = await battery();
    events.emit('connected', { battery: b });
  }

  async function updatePose() {
    const w = await sensors.readWheels(link, left, right);
    const pose = odometry.update(w.left.rotationCount, w.right.rotationCount);
    events.emit('pose', pose);
    return { wheels: w, pose };
  }

  async function coast() {
    await wheels.coast();
    moving = false;
  }

  // Every move ends on the drive train's wheel counts, whatever the motors do past a limit.
  const wheels = createWheelMoves({
    link, left, right, power: profile.motorPower, pollMs, stopRequested: () => stopRequested,
    readWheels: async () => (await updatePose()).wheels,
  });
  async function move(go) {
    moving = true;
    try {
      return await go();
    } finally {
      moving = false;
    }
  }

  const pressed = () => sensors.readTouch(link, touch);
  const fresh = (move) => {
    stopRequested = false;
    return move();
  };

  async function drive(cm) {
    const wheelDeg = driveTrain.straightWheelDeg(cm);
    if (wheelDeg === 0) return { interrupted: false };
    // Driving forward, the bumper stops the robot (the wheels would stall at the wall).
    return move(() => wheels.straight(wheelDeg, pressed));
  }

  /** Spins to the whole wheel degrees of the cumulative intended turn (rounding never accumulates). */
  async function turn(degreesLeft) {
    const before = driveTrain.spinWheelDeg(turnMilli);
    turnMilli += Math.round(degreesLeft * MILLI);
    const spin = driveTrain.spinWheelDeg(turnMilli) - before;
    if (spin === 0) return { interrupted: false };
    return move(() => wheels.spin(spin));
  }

  async function forwardUntilBump() {
    return move(() => wheels.straight(driveTrain.straightWheelDeg(profile.forwardUntilBumpMaxCm), pressed));
  }

  /** Every sensor at once (what the panel's monitors show). */
  async function snapshot(wanted = null) {
    const want = (name) => !wanted || wanted.has(name);
    const s = {};
    if (want('bump')) s.bumped = await pressed();
    if (want('distance')) s.distanceCm = await sensors.readUltrasonic(link, sonar);
    if (want('colour')) {
      const rgb = await sensors.readColourRgb(link, colour);
      s.colour = { ...rgb, name: classifier.classify([rgb.r, rgb.g, rgb.b]) };
    }
    if (want('goal')) s.goalReached = await goalReached(s);
    if (wanted && wanted.has('wheels')) {
      const { wheels, pose } = await updatePose();
      s.wheels = { left: wheels.left.rotationCount, right: wheels.right.rotationCount };
      s.heading = pose.heading;
    }
    return s;
  }

  async function goalReached(s) {
    if (goal === 'marker') return sensors.readTouch(link, GOAL_MARKER_PORT);
    if (goal === 'colour') {
      const c = s.colour || (await sensors.readColourRgb(link, colour));
      return classifier.matches([c.r, c.g, c.b], goalColour);
    }
    return false;
  }

  /** The sensors a run reads after each step: the goal's, and those its reporters read (their `reads`). */
  function wantedFor(names) {
    return new Set(['goal', ...[...names].map((name) => primitives[name].reads).filter(Boolean)]);
  }

  // What a program run reads, refreshed after every action (the machine senses synchronously).
  let wanted = null;
  let snap = null;
  let runStart = null; // heading and tacho count from here, as the simulator's from its start pose
  let errorsBefore = 0;
  let lastMoved = false;
  let onStepOf = () => {};

  /** A move that ends with the front bumper's feel: the bump, and the end of `moving?`. */
  async function moveStep(move, feelsBump) {
    await move();
    // As the simulator counts (sim/sim-robot.js): what the front bumper feels after the move is
    // the bump, and ends `moving?` (the wheels slip against a wall, so odometry cannot tell).
    const bumped = feelsBump && (await pressed());
    lastMoved = !bumped;
    return bumped;
  }

  /** Any other action (and idle): nothing the bumper counts, and `moving?` is false after it. */
  async function stillStep(act) {
    await act;
    lastMoved = false;
    return false;
  }

  /** A turn's angle as the simulator takes it: a variable holding no number turns by nothing. */
  function angleOf(deg) {
    const angle = deg === undefined ? profile.turnAngleDeg : Number(deg);
    return Number.isFinite(angle) ? angle : 0;
  }

  // The language's primitives on the tethered brick (lang/robot-contract.js). A reporter names
  // the sensor it reads (snapshot's 'bump', 'distance', 'colour', 'wheels' or 'goal'), so a run
  // reads after each step only what its program senses.
  const primitives = checkPrimitiveMap({
    forward: () => moveStep(() => drive(profile.stepLengthCm), true),
    backward: () => moveStep(() => drive(-profile.stepLengthCm), false),
    left: (deg) => stillStep(turn(angleOf(deg))),
    right: (deg) => stillStep(turn(-angleOf(deg))),
    'turn-around': () => stillStep(turn(180)),
    stop: () => stillStep(coast()),
    'forward-until-bump': () => moveStep(forwardUntilBump, true),
    wait: (ms) => stillStep(clock.sleep(Math.max(0, Number(ms) || 0))),
    beep: () => stillStep(link.send('playTone', { frequencyHz: 880, durationMs: 100 })),
    terminate: () => stillStep(coast()), // the motors coast and the run ends; the link stays
    'obstacle-ahead?': reads('distance', () => snap.distanceCm < profile.obstacleThresholdCm),
    'bumped?': reads('bump', () => snap.bumped),
    distance: reads('distance', () => snap.distanceCm),
    'colour-ahead?': reads('colour', (target) => classifier.matches([snap.colour.r, snap.colour.g, snap.colour.b], target)),
    colour: reads('colour', () => snap.colour.name),
    'moving?': () => lastMoved,
    heading: reads('wheels', () => headingSinceStart(runStart.heading, snap.heading)),
    // RotationCount: on a real robot the wheels slip against a wall, so after a bump this
    // reads more than the simulator's, whose wheels stop with the body (docs/nxt.md).
    tacho: reads('wheels', () => meanWheelDeg(snap.wheels.left - runStart.wheels.left, snap.wheels.right - runStart.wheels.right)),
    'error?': () => errorsReported > errorsBefore,
    'food-ahead?': () => false,
    'goal-reached?': reads('goal', () => snap.goalReached),
    'colour-number': reads('colour', () => approximateRgb(snap.colour.r, snap.colour.g, snap.colour.b)),
  }, 'the NXT');

  // The robot the program loop (sim/run-program.js) drives.
  const programRobot = {
    primitives,
    idle: () => stillStep(undefined), // a step passes
    interrupted() {
      if (closed) throw closedError(closed);
      return stopRequested;
    },
    async afterStep(step, action, event) {
      snap = await snapshot(wanted);
      onStepOf({ step, action: action.name, arg: action.arg, node: action.node, pose: odometry.pose, bump: (event & BUMP) !== 0, sensors: snap });
    },
  };

  /**
   * Plays a program tethered: the same loop and counters as `evobot run` (sim/run-program.js).
   * @param {object} program a Program AST
   * @param {{steps?: number, seed?: number, onStep?: function(object)}} [opts]
   */
  async function run(program, { steps = 300, seed = 0, onStep = () => {} } = {}) {
    const compiled = lang.compile(program);
    wanted = wantedFor(sensorsUsed(program));
    snap = await snapshot(wanted);
    // On the goal already (a second run without moving the robot back) the run would "succeed" in 0 steps.
    if (snap.goalReached) {
      throw new NxtLinkError('the goal is already reached before step 1: put the robot back on the arena\'s start and play again (an emulated brick: restart `evobot nxt emulate`; the app\'s "try without a robot" brick: Reset)', 'GOAL_AT_START');
    }
    runStart = snap;
    errorsBefore = errorsReported;
    lastMoved = false;
    onStepOf = onStep;
    stopRequested = false;
    running = true;
    let outcome;
    try {
      outcome = await runProgramAsync(compiled, programRobot, { steps, seed });
    } catch (err) {
      // Safety: whatever went wrong, the motors coast if the link still works, and the user is told.
      report(err);
      if (!closed) await coast().catch(() => {});
      throw err;
    } finally {
      running = false;
    }
    const { goalReached, moves, turns, obstaclesDetected, bumps, stopped, maze } = outcome;
    return {
      goalReached, steps: outcome.steps, moves, turns, obstaclesDetected, bumps, stopped, fitness: { maze }, pose: odometry.pose,
    };
  }

  return {
    on: events.on,
    start,
    run,
    primitives, // the language's words on this brick (lang/robot-contract.js)
    sensors: () => snapshot(null),
    // Thesis Table 3.1 (NXTLogo), one method each. A new command clears an earlier stop().
    forward: (cm = profile.stepLengthCm) => fresh(() => drive(cm)),
    backward: (cm = profile.stepLengthCm) => fresh(() => drive(-cm)),
    forwardUntilBump: () => fresh(forwardUntilBump),
    turnLeft: (deg = profile.turnAngleDeg) => fresh(() => turn(deg)),
    turnRight: (deg = profile.turnAngleDeg) => fresh(() => turn(-deg)),
    /** Stops any running move (coast), preempting it. */
    async stop() {
      stopRequested = true;
      await coast();
    },
    bumpData: pressed,
    colourData: async () => ({ ...(await sensors.readColourRgb(link, colour)), ...(await sensors.readColourNumber(link, colour)) }),
    ultrasonicData: () => sensors.readUltrasonic(link, sonar),
    angleData: async () => (await updatePose()).pose.heading,
    tachoData: async () => {
      const { wheels } = await updatePose();
      return { left: wheels.left.rotationCount, right: wheels.right.rotationCount };
    },
    moving: async () => {
      const { wheels } = await updatePose();
      return wheels.left.running || wheels.right.running;
    },
    /**
     * Live monitors while idle: a 'sensors' event ({bumped, distanceCm, colour, goalReached, tacho:
     * {left, right} RotationCount degrees, pose}) every intervalMs, skipped while a move or a program
     * runs (they refresh the sensors themselves). The wheels are read anyway for the odometry.
     */
    startMonitoring(intervalMs = 250) {
      clock.clearInterval(monitorTimer);
      let busy = false;
      monitorTimer = clock.setInterval(async () => {
        if (busy || moving || running || closed) return;
        busy = true;
        try {
          const s = await snapshot(null);
          const { wheels, pose } = await updatePose();
          events.emit('sensors', { ...s, tacho: { left: wheels.left.rotationCount, right: wheels.right.rotationCount }, pose });
        } catch (err) {
          report(err);
        } finally {
          busy = false;
        }
      }, intervalMs, { unref: true });
    },
    stopMonitoring: () => clock.clearInterval(monitorTimer),
    /** Pops the most recent error message (thesis `get-errors`), or null. */
    getErrors: () => (errors.length ? errors.pop() : null),
    battery,
    get pose() { return odometry.pose; },
    get isMoving() { return moving; },
    /** Thesis `terminate`: motors coast if the link still works, then the connection closes. */
    async terminate() {
      clock.clearInterval(keepAliveTimer);
      clock.clearInterval(monitorTimer);
      stopRequested = true;
      if (!closed) {
        try {
          await coast();
          await link.call('getBatteryLevel'); // a round trip: the coast commands have been taken
        } catch (err) {
          report(err);
        }
        await link.close('terminated');
      }
    },
    /** Sleep timeout of the brick in ms (0 = never), for the panel. */
    sleepTimeout: async () => (await link.call('getProperty', { property: Property.SLEEP_TIMEOUT })).value,
  };
}

module.exports = { createNxtRobot, sensorsUsed, GOAL_MARKER_PORT };
