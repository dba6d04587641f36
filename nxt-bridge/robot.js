'use strict';
// NxtRobot: the Robot interface on a tethered NXT with the stock firmware. The same language
// machine that drives the simulator drives the brick: each action becomes direct commands (tacho-
// limited synchronised moves, spins by angle from the robot profile), the sensors are refreshed
// between actions, and the pose comes from RotationCount odometry. Pure: runs in Node and the app.
const lang = require('../lang');
const { makeProfile } = require('../sim/profile');
const { createColourClassifier } = require('../sim/colour-sensor');
const { mazeFitness } = require('../sim/metrics');
const { createRng } = require('../sim/rng');
const { createDriveTrain, MILLI } = require('../sim/drive-train');
const { headingSinceStart, meanWheelDeg } = require('../sim/odometer');
const { OutputPort, OutputMode, RegulationMode, RunState, SensorType, SensorMode, Property } = require('./constants');
const sensors = require('./sensors');
const { createOdometry } = require('./odometry');
const { createEmitter } = require('./emitter');
const { NxtLinkError, closedError } = require('./errors');

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
const GOAL_MARKER_PORT = 1; // S2: the emulator's goal marker (docs/nxt.md)
const PROGRAM_SEED_SALT = 0x5bd1e995; // as the simulator's episode runner: `random` gets its own stream
const MOVES = new Set(['forward', 'backward', 'forward-until-bump']);
const TURNS = new Set(['left', 'right', 'turn-around']);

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
  // Positive turn ratio slows MotorOne (the lower port): with the left wheel as MotorOne, +100 spins left.
  const leftSpinRatio = left < right ? 100 : -100;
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
    clearInterval(keepAliveTimer);
    clearInterval(monitorTimer);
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
    await updatePose();
    keepAliveTimer = setInterval(keepAlive, keepAliveMs);
    if (keepAliveTimer.unref) keepAliveTimer.unref();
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
    // One telegram for all outputs (port 0xFF): both wheels stop in the same firmware tick, so a
    // straight move stopped by the bumper stays straight.
    await link.send('setOutputState', {
      port: OutputPort.ALL, power: 0, mode: OutputMode.COAST, regulationMode: 0, turnRatio: 0, runState: RunState.IDLE, tachoLimit: 0,
    });
    moving = false;
  }

  /**
   * A tacho-limited synchronised move of both wheels (§7.1, §7.2); resolves when the brick reports
   * both idle, or when `until()` turns true or stop() is called (then the motors coast).
   */
  async function syncMove({ power, limit, turnRatio, until }) {
    if (limit <= 0) return { interrupted: false };
    const drive = (p) => ['setOutputState', {
      port: p, power, mode: OutputMode.MOTOR_ON | OutputMode.REGULATED, regulationMode: RegulationMode.MOTOR_SYNC,
      turnRatio, runState: RunState.RUNNING, tachoLimit: limit,
    }];
    // Both block counters reset (the sync error is computed from them), then both motors in one burst.
    await link.sendBurst([
      ['resetMotorPosition', { port: left, relative: true }], ['resetMotorPosition', { port: right, relative: true }],
      drive(Math.min(left, right)), drive(Math.max(left, right)),
    ]);
    moving = true;
    const expectedMs = (limit / (Math.abs(power) / 100)) * 3 + 5000;
    const started = Date.now();
    for (;;) {
      await sleep(pollMs);
      const { wheels } = await updatePose();
      if (stopRequested) return { interrupted: true }; // stop() has already set the motors coasting
      if (!wheels.left.running && !wheels.right.running) break;
      if (until && (await until())) {
        await coast();
        await updatePose(); // the wheels turned on between the last sample and the coast: count that too
        return { interrupted: true };
      }
      if (Date.now() - started > expectedMs) {
        await coast();
        throw new NxtLinkError(`the move did not finish within ${Math.round(expectedMs)} ms (wheels blocked?)`, 'MOVE_TIMEOUT');
      }
    }
    moving = false;
    return { interrupted: false };
  }

  const pressed = () => sensors.readTouch(link, touch);
  const fresh = (move) => {
    stopRequested = false;
    return move();
  };

  async function drive(cm) {
    const wheelDeg = driveTrain.straightWheelDeg(cm);
    // Driving forward, the bumper stops the robot (the wheels would stall at the wall).
    return syncMove({ power: Math.sign(wheelDeg) * profile.motorPower, limit: Math.abs(wheelDeg), turnRatio: 0, until: wheelDeg > 0 ? pressed : null });
  }

  /** Spins to the whole wheel degrees of the cumulative intended turn (rounding never accumulates). */
  async function turn(degreesLeft) {
    const before = driveTrain.spinWheelDeg(turnMilli);
    turnMilli += Math.round(degreesLeft * MILLI);
    const spin = driveTrain.spinWheelDeg(turnMilli) - before;
    return syncMove({ power: profile.motorPower, limit: Math.abs(spin), turnRatio: spin >= 0 ? leftSpinRatio : -leftSpinRatio });
  }

  async function forwardUntilBump() {
    return syncMove({ power: profile.motorPower, limit: driveTrain.straightWheelDeg(profile.forwardUntilBumpMaxCm), turnRatio: 0, until: pressed });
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

  function wantedFor(names) {
    const wanted = new Set(['goal']);
    if (names.has('obstacle-ahead?') || names.has('distance')) wanted.add('distance');
    if (names.has('bumped?')) wanted.add('bump');
    if (names.has('colour-ahead?') || names.has('colour')) wanted.add('colour');
    if (names.has('heading') || names.has('tacho')) wanted.add('wheels');
    return wanted;
  }

  /**
   * Plays a program tethered: the same counters as `evobot run` (sim/episode.js).
   * @param {object} program a Program AST
   * @param {{steps?: number, seed?: number, onStep?: function(object)}} [opts]
   */
  async function run(program, { steps = 300, seed = 0, onStep = () => {} } = {}) {
    const compiled = lang.compile(program);
    const wanted = wantedFor(sensorsUsed(program));
    const rng = createRng((seed ^ PROGRAM_SEED_SALT) >>> 0);
    const threshold = profile.obstacleThresholdCm;
    let snap = await snapshot(wanted);
    // On the goal already (a second run without moving the robot back) the run would "succeed" in 0 steps.
    if (snap.goalReached) {
      throw new NxtLinkError('the goal is already reached before step 1: put the robot back on the arena\'s start and play again (an emulated brick: restart `evobot nxt emulate`; the app\'s "try without a robot" brick: Reset)', 'GOAL_AT_START');
    }
    const start = snap; // heading and tacho count from here, as the simulator's from its start pose
    const errorsBefore = errorsReported;
    let stopped = false;
    let obstacleSeen = false;
    let lastMoved = false;
    const machine = lang.createMachine(compiled, {
      random: rng.next,
      sense(name, arg) {
        switch (name) {
          case 'obstacle-ahead?': {
            const seen = snap.distanceCm < threshold;
            if (seen) obstacleSeen = true;
            return seen;
          }
          case 'distance': return snap.distanceCm;
          case 'bumped?': return snap.bumped;
          case 'colour-ahead?': return classifier.matches([snap.colour.r, snap.colour.g, snap.colour.b], arg);
          case 'colour': return snap.colour.name;
          case 'moving?': return lastMoved;
          case 'food-ahead?': return false;
          case 'goal-reached?': return snap.goalReached;
          case 'heading': return headingSinceStart(start.heading, snap.heading);
          // RotationCount: on a real robot the wheels slip against a wall, so after a bump this
          // reads more than the simulator's, whose wheels stop with the body (docs/nxt.md).
          case 'tacho': return meanWheelDeg(snap.wheels.left - start.wheels.left, snap.wheels.right - start.wheels.right);
          case 'error?': return errorsReported > errorsBefore;
          default: throw new NxtLinkError(`the NXT has no sensor '${name}'`, 'NO_SENSOR');
        }
      },
    });
    const counters = { steps: 0, moves: 0, turns: 0, obstaclesDetected: 0, bumps: 0 };
    stopRequested = false;
    running = true;
    try {
      await playSteps();
    } catch (err) {
      // Safety: whatever went wrong, the motors coast if the link still works, and the user is told.
      report(err);
      if (!closed) await coast().catch(() => {});
      throw err;
    } finally {
      running = false;
    }
    return {
      goalReached: Boolean(snap.goalReached),
      ...counters,
      stopped,
      fitness: { maze: mazeFitness({ maxSteps: steps, ...counters, goalReached: Boolean(snap.goalReached) }) },
      pose: odometry.pose,
    };

    async function playSteps() {
      for (let step = 1; step <= steps && !snap.goalReached; step++) {
        if (closed) throw closedError(closed);
        if (stopRequested) { stopped = true; break; }
        obstacleSeen = false;
        const action = machine.next();
        let bumped = false;
        await perform(action);
        if (MOVES.has(action.name)) {
          counters.moves += 1;
          // As the simulator counts (sim/episode.js): what the front bumper feels after the move is
          // the bump, and ends `moving?` (the wheels slip against a wall, so odometry cannot tell).
          bumped = action.name !== 'backward' && (await pressed());
          lastMoved = !bumped;
        } else {
          lastMoved = false;
          if (TURNS.has(action.name)) counters.turns += 1;
        }
        if (bumped) counters.bumps += 1;
        if (obstacleSeen) counters.obstaclesDetected += 1;
        counters.steps = step;
        snap = await snapshot(wanted);
        onStep({ step, action: action.name, arg: action.arg, node: action.node, pose: odometry.pose, bump: bumped, sensors: snap });
        if (action.name === 'terminate') break; // the motors coast (perform) and the run ends; the link stays
      }
    }
  }

  /** A turn's angle as the simulator takes it: a variable holding no number turns by nothing. */
  function angleOf(action) {
    const angle = action.arg === undefined ? profile.turnAngleDeg : Number(action.arg);
    return Number.isFinite(angle) ? angle : 0;
  }

  async function perform(action) {
    const stepCm = profile.stepLengthCm;
    switch (action.name) {
      case 'forward': return drive(stepCm);
      case 'backward': return drive(-stepCm);
      case 'forward-until-bump': return forwardUntilBump();
      case 'left': return turn(angleOf(action));
      case 'right': return turn(-angleOf(action));
      case 'turn-around': return turn(180);
      case 'stop':
      case 'terminate': return coast();
      case 'beep': return link.send('playTone', { frequencyHz: 880, durationMs: 100 });
      case 'wait': return sleep(Math.max(0, Number(action.arg) || 0));
      default: return undefined; // idle: a step passes
    }
  }

  return {
    on: events.on,
    start,
    run,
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
      clearInterval(monitorTimer);
      let busy = false;
      monitorTimer = setInterval(async () => {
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
      }, intervalMs);
      if (monitorTimer.unref) monitorTimer.unref();
    },
    stopMonitoring: () => clearInterval(monitorTimer),
    /** Pops the most recent error message (thesis `get-errors`), or null. */
    getErrors: () => (errors.length ? errors.pop() : null),
    battery,
    get pose() { return odometry.pose; },
    get isMoving() { return moving; },
    /** Thesis `terminate`: motors coast if the link still works, then the connection closes. */
    async terminate() {
      clearInterval(keepAliveTimer);
      clearInterval(monitorTimer);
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
