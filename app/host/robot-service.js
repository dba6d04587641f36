'use strict';
// The robot panel's host side (Node, both shells): one tethered NXT at a time, reached through
// nxt-bridge (a serial port, a brick found by name, or an emulated brick in this process for
// "try without a robot"). Calls come through the host handler table; what the robot reports
// (battery, sensors, each step of a run, errors, a lost link) is pushed to every attached client.
// When the last client goes away (the browser tab closed), the motors coast and the link closes.
const { connect, listBricks } = require('../../nxt-bridge/connect-node');
const { createLink } = require('../../nxt-bridge/link');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { listRegistered } = require('../../nxt-bridge/emulator/registry-node');
const { createEmulatedArenas } = require('./emulated-arena');
const { describeJsonError } = require('../../lang/json-problem');
const { makeProfile } = require('../../sim/profile');
const { profileProblem } = require('../../sim/profile-check');
const { visible } = require('../../lang/visible-text');
const { parseArenaText } = require('../../sim/arenas');
const { parse } = require('../../lang');
const { HostError } = require('./validate');
const { generateNxc } = require('../../nxc/generate');
const { compileNxc } = require('../../nxc/compile-node');
const { uploadFile, runOnBrick, stopOnBrick, outcomeOf } = require('../../nxt-bridge/on-brick');
const { isAllowedDevicePath } = require('./device-path');

const MONITOR_MS = 250;
const EMULATED_NAME = 'Emulated NXT';
const BRICK_FILE = 'evobot.rxe'; // "Download to robot" puts the program here (the brick's menu lists it as evobot)
const ON_BRICK_POLL_MS = 200;

/** What each drive command does on the robot (thesis Table 3.1 names). */
const DRIVE = {
  forward: (robot, amount) => robot.forward(amount),
  backward: (robot, amount) => robot.backward(amount),
  left: (robot, amount) => robot.turnLeft(amount),
  right: (robot, amount) => robot.turnRight(amount),
  'forward-until-bump': (robot) => robot.forwardUntilBump(),
};

function parseJsonField(method, field, text) {
  try {
    return JSON.parse(text);
  } catch (err) {
    throw new HostError(`${method}: '${field}' is ${describeJsonError(text, err).text}`);
  }
}

/** An arena from the renderer (the project's current arena, as JSON text); errors name the field. */
function arenaFrom(method, text) {
  try {
    return parseArenaText(text, 'the project\'s arena');
  } catch (err) {
    throw new HostError(`${method}: ${err.message}`, 'bad-arena');
  }
}

function profileFrom(method, text) {
  if (text === undefined) return makeProfile();
  const overrides = parseJsonField(method, 'profile', text);
  const problem = profileProblem(overrides);
  if (problem) {
    throw new HostError(`${method}: the robot profile is not valid: ${problem.path || 'profile'}: expected ${problem.expected}, got ${visible(String(JSON.stringify(problem.value))).slice(0, 40)}`, 'bad-profile');
  }
  return makeProfile(overrides);
}

/** The start pose of a run: the arena's start (chosen by seed, as the simulator does). */
function startPoseOf(arena, seed) {
  return arena.start[Math.abs(seed) % arena.start.length];
}

/** A start pose given as JSON text {x, y, heading} (a robot of several in the arena starts where its tab says). */
function startFrom(method, text) {
  const start = parseJsonField(method, 'start', text);
  const ok = start !== null && typeof start === 'object' && ['x', 'y', 'heading'].every((k) => typeof start[k] === 'number' && Number.isFinite(start[k]));
  if (!ok) throw new HostError(`${method}: 'start' must be a start pose {"x", "y", "heading"} of numbers`, 'bad-request');
  return { x: start.x, y: start.y, heading: start.heading };
}

/**
 * How `goal-reached?` is sensed unless the caller says: an emulated brick has the goal marker
 * on S2 (docs/nxt.md); a real robot sees the goal's colour.
 */
function defaultGoal(kind, path) {
  if (kind === 'emulated' || listRegistered().some((e) => e.path === path)) return 'marker';
  return 'colour';
}

/** A workspace program compiled by nbc for the brick; nbc's problems become HostErrors. */
function executable(method, text, { steps, profile, goal, goalColour }) {
  let program;
  try {
    program = parse(text, { source: 'the workspace program' });
  } catch (err) {
    throw new HostError(`${method}: ${err.message}`, 'bad-program');
  }
  try {
    return compileNxc(generateNxc(program, profile, { steps, goal, goalColour }), { nbc: process.env.EVOBOT_NBC || 'nbc' });
  } catch (err) {
    if (!err.userFacing) throw err;
    throw new HostError(`${method}: ${err.message}`, err.code === 'NBC_MISSING' ? 'nbc-missing' : 'compile-failed');
  }
}

/**
 * @param {{connectBrick?: typeof connect, listPorts?: typeof listBricks, emulatedArenas?: object, emulatedName?: string}} [deps]
 *   connectBrick, listPorts: for tests; emulatedArenas: the host's one arena of emulated bricks
 *   (emulated-arena.js, shared by the links), emulatedName: this link's emulated brick's name
 */
function createRobotService({ connectBrick = connect, listPorts = listBricks, emulatedArenas = createEmulatedArenas(), emulatedName = EMULATED_NAME } = {}) {
  const clients = new Set();
  let session = null; // {robot, link, path, name, kind, profile, emulator}
  let playing = null; // the outcome promise of a running program
  let stopOnBrickRequested = false; // robot.stop while a program runs on the brick
  let leftRunning = null; // the path of a brick whose on-brick run lost its link: stopped once it answers again

  function emit(event, data) {
    for (const send of clients) send(event, data);
  }

  function requireSession(method) {
    if (!session) throw new HostError(`${method}: no robot is connected; connect first`, 'not-connected');
    return session;
  }

  function requireIdle(method) {
    const s = requireSession(method);
    if (playing) throw new HostError(`${method}: a program is playing on the robot; stop it first`, 'busy');
    return s;
  }

  // A brick in the host's emulated arena (emulated-arena.js), shared with the other link's.
  function emulatedLink(arena, profile, { speed, seed, start }) {
    let brick;
    try {
      brick = emulatedArenas.join({ arena, profile, seed, speed, name: emulatedName, start: start || startPoseOf(arena, seed) });
    } catch (err) {
      if (!err.userFacing) throw err;
      throw new HostError(`robot.connect: the emulated robot cannot join the arena: ${err.message}`, 'bad-start');
    }
    return { link: createLink(brick.transport, { sendSpacingMs: 0 }) };
  }

  async function openLink(p, profile, arena, start) {
    if (p.emulate) {
      if (!arena) throw new HostError('robot.connect: an emulated robot needs the arena it drives in', 'bad-request');
      const { link } = emulatedLink(arena, profile, { speed: p.speed || 1, seed: p.seed || 0, start });
      return { link, path: 'emulated', kind: 'emulated' };
    }
    const target = p.port ? { port: p.port } : p.name ? { name: p.name } : null;
    if (!target) throw new HostError('robot.connect: give a port, a brick name, or emulate: true', 'bad-request');
    if (p.port && !isAllowedDevicePath(p.port, listRegistered().map((e) => e.path))) {
      throw new HostError(`could not connect to port ${p.port}: it is neither a serial port nor an emulated NXT running here (see 'evobot nxt list')`, 'bad-port');
    }
    const linkOptions = { replyTimeoutMs: p.timeoutMs || 1000 };
    if (p.sendSpacingMs !== undefined) linkOptions.sendSpacingMs = p.sendSpacingMs;
    try {
      const { link, path } = await connectBrick(target, linkOptions);
      return { link, path, kind: 'serial' };
    } catch (err) {
      throw new HostError(`could not connect to ${p.port ? `port ${p.port}` : `the NXT named '${p.name}'`}: ${err.message}`, 'connect-failed');
    }
  }

  function wire(robot, ownSession) {
    const current = () => session === ownSession;
    robot.on('battery', (b) => current() && emit('robot.battery', b));
    robot.on('sensors', (s) => current() && emit('robot.sensors', s));
    robot.on('error', (err) => current() && emit('robot.error', { message: err.message, code: err.code || null }));
    robot.on('disconnected', ({ reason }) => {
      if (!current()) return;
      session = null;
      emit('robot.disconnected', { reason: reason || 'closed', expected: reason === 'terminated' });
    });
  }

  // The program a lost link left running on this brick is stopped (motors coast) as it answers again.
  async function stopLeftRunning(link) {
    leftRunning = null;
    const current = await link.request('getCurrentProgramName').catch(() => null);
    if (!current || !current.ok || current.values.fileName !== BRICK_FILE) return;
    await stopOnBrick(link).catch(() => {});
    emit('robot.error', { message: `${BRICK_FILE} ran on on the brick after the link was lost: stopped now`, code: 'stopped-left-running' });
  }

  async function startRobot(p) {
    const profile = profileFrom('robot.connect', p.profile);
    const arena = p.arena === undefined ? null : arenaFrom('robot.connect', p.arena);
    const start = p.start === undefined ? null : startFrom('robot.connect', p.start);
    const opened = await openLink(p, profile, arena, start);
    if (leftRunning === opened.path) await stopLeftRunning(opened.link);
    const goal = p.goal || defaultGoal(opened.kind, opened.path);
    // From here on the link is open (an emulated brick is running): any failure closes it, so
    // nothing is left answering, polling or timing out after the error was reported.
    let own = null;
    try {
      const goalColour = (arena && arena.goal && arena.goal.colour) || 'yellow';
      // Odometry starts where the simulator's robot starts, so the ghost and the simulated path share a frame.
      const robot = createNxtRobot(opened.link, {
        profile, pollMs: p.pollMs || 10, goal,
        goalColour,
        startPose: start || (arena ? startPoseOf(arena, p.seed || 0) : undefined),
      });
      own = { robot, link: opened.link, path: opened.path, kind: opened.kind, profile, goal, goalColour };
      session = own;
      wire(robot, own);
      await robot.start();
      own.battery = await robot.battery();
    } catch (err) {
      if (own && session === own) session = null;
      await opened.link.close('start failed').catch(() => {});
      throw new HostError(`connected to ${opened.path}, but the NXT did not answer as expected: ${err.message}`, 'start-failed');
    }
    own.robot.startMonitoring(MONITOR_MS);
    return own;
  }

  // Downloads and on-brick runs own the link: the monitors pause, and a run counts as playing.
  async function onBrick(s, work) {
    s.robot.stopMonitoring();
    const job = work();
    playing = job;
    try {
      return await job;
    } finally {
      playing = null;
      if (session === s) s.robot.startMonitoring(MONITOR_MS);
    }
  }

  async function upload(s, p) {
    const rxe = executable('robot.download', p.program, { steps: p.steps, profile: s.profile, goal: s.goal, goalColour: s.goalColour });
    try {
      return await uploadFile(s.link, BRICK_FILE, rxe, { onProgress: (progress) => emit('robot.upload', progress) });
    } catch (err) {
      throw new HostError(`robot.download: ${err.message}`, err.code === 'NO_SPACE' ? 'no-space' : 'upload-failed');
    }
  }

  async function disconnect() {
    const s = session;
    if (!s) return { disconnected: false };
    s.robot.stopMonitoring();
    await s.robot.terminate();
    if (session === s) {
      session = null;
      emit('robot.disconnected', { reason: 'terminated', expected: true });
    }
    return { disconnected: true };
  }

  return {
    /** Adds a client's event sink; returns detach. The last detach stops and releases the robot. */
    attach(send) {
      clients.add(send);
      return () => {
        clients.delete(send);
        if (clients.size === 0 && session) {
          session.robot.stop().catch(() => {}).finally(() => disconnect().catch(() => {}));
        }
      };
    },

    async ports() {
      const found = await listPorts({ timeoutMs: 1500 });
      return found.map((p) => ({ path: p.path, kind: p.kind, name: p.info ? p.info.name : null, error: p.error || null }));
    },

    async connect(p) {
      if (session) await disconnect();
      const s = await startRobot(p);
      const status = { path: s.path, kind: s.kind, goal: s.goal, battery: s.battery, pose: s.robot.pose };
      emit('robot.connected', status);
      return status;
    },

    disconnect,

    async status() {
      if (!session) return { connected: false };
      return { connected: true, path: session.path, kind: session.kind, playing: Boolean(playing), pose: session.robot.pose };
    },

    async sensors() {
      const s = requireIdle('robot.sensors');
      const readings = await s.robot.sensors();
      const tacho = await s.robot.tachoData();
      return { ...readings, tacho, pose: s.robot.pose };
    },

    async drive({ command, amount }) {
      const s = requireIdle('robot.drive');
      const result = await DRIVE[command](s.robot, amount);
      const pose = s.robot.pose;
      emit('robot.pose', pose);
      return { interrupted: Boolean(result && result.interrupted), pose };
    },

    /** Both motors coast; a running move or program stops after its current step (on the brick: STOPPROGRAM). */
    async stop() {
      const s = requireSession('robot.stop');
      stopOnBrickRequested = true;
      await s.robot.stop();
      return { stopped: true };
    },

    /** Compiles the program (nbc) and writes it to the brick as evobot.rxe, verified; robot.upload events report progress. */
    async download(p) {
      const s = requireIdle('robot.download');
      return onBrick(s, () => upload(s, p));
    },

    /**
     * Downloads the program, runs it on the brick with no cable in the loop (STARTPROGRAM, then a
     * poll every 200 ms until it ends) and returns its result file's counters as robot.play's outcome.
     */
    async runOnBrick(p) {
      const s = requireIdle('robot.runOnBrick');
      return onBrick(s, async () => {
        await upload(s, p);
        stopOnBrickRequested = false;
        try {
          const start = s.robot.pose; // where the robot stands: its odometry path starts there
          const result = await runOnBrick(s.link, BRICK_FILE, { pollMs: ON_BRICK_POLL_MS, shouldStop: () => stopOnBrickRequested });
          const outcome = outcomeOf(result, p.steps, s.profile, start);
          emit('robot.done', outcome);
          return outcome;
        } catch (err) {
          if (!s.link.closed) await stopOnBrick(s.link).catch(() => {});
          else leftRunning = s.path;
          throw new HostError(`robot.runOnBrick: ${err.message}`, err.code === 'CLOSED' ? 'disconnected' : 'run-failed');
        }
      });
    },

    /** The workspace program as an .rxe (base64) for "Save .rxe" in the NXC view. */
    async compile(p) {
      const profile = profileFrom('nxc.compile', p.profile);
      const rxe = executable('nxc.compile', p.program, { steps: p.steps, profile, goal: p.goal || 'colour', goalColour: 'yellow' });
      return { base64: rxe.toString('base64'), bytes: rxe.length };
    },

    async play(p) {
      const s = requireIdle('robot.play');
      let program;
      try {
        program = parse(p.program, { source: 'the workspace program' });
      } catch (err) {
        throw new HostError(`robot.play: ${err.message}`, 'bad-program');
      }
      const run = s.robot.run(program, {
        steps: p.steps,
        seed: p.seed || 0,
        onStep: (step) => emit('robot.step', { step: step.step, action: step.action, arg: step.arg, pose: step.pose, bump: step.bump, sensors: step.sensors }),
      });
      playing = run;
      try {
        const outcome = await run;
        emit('robot.done', outcome);
        return outcome;
      } catch (err) {
        const code = { CLOSED: 'disconnected', GOAL_AT_START: 'goal-at-start' }[err.code] || 'run-failed';
        throw new HostError(err.message, code);
      } finally {
        playing = null;
      }
    },

    async errors() {
      const s = requireSession('robot.errors');
      const list = [];
      for (let e = s.robot.getErrors(); e !== null; e = s.robot.getErrors()) list.push(e);
      return list;
    },

    /** Drops the robot without waiting for it (the host is closing). */
    async close() {
      if (session) await disconnect().catch(() => {});
    },
  };
}

module.exports = { createRobotService, DRIVE_COMMANDS: Object.keys(DRIVE), startPoseOf };
