'use strict';
// `evobot nxt <list|info|run|upload|drive|emulate>`: the LEGO NXT over Bluetooth serial, or its emulator.
const { parseOptions, formatUsage, UsageError } = require('../args');
const { arenaArg, programArg, startsArg } = require('../inputs');
const { MAX_ROBOTS } = require('../../sim/arena-bodies');
const { MAX_STEPS } = require('../../sim/limits');
const { REALISTIC, realismOptions } = require('../../nxt-bridge/emulator/realism');

const summary = 'LEGO NXT: list, info, run a program tethered or on the brick, upload, drive, emulate a brick on a pty';

const TARGET = {
  port: { type: 'string', arg: 'path', help: 'the serial port (e.g. /dev/rfcomm0, or an emulator\'s pty)' },
  name: { type: 'string', arg: 'brick name', help: 'the NXT (or emulator) that answers to this name' },
  address: { type: 'string', arg: 'bluetooth address', help: 'the NXT with this Bluetooth address' },
  timeout: { type: 'integer', default: 1000, min: 1, help: 'ms to wait for each reply' },
};
const JSON_OPTION = { json: { type: 'boolean', default: false, help: 'print JSON on stdout' } };
const LIST_OPTIONS = {
  bluetooth: { type: 'boolean', default: false, help: 'also search for Bluetooth devices nearby (connect to one with --address)' },
  ...JSON_OPTION,
};
const INFO_OPTIONS = { ...TARGET, ...JSON_OPTION };
const RUN_OPTIONS = {
  ...TARGET,
  program: { type: 'string', arg: 'file|-', help: "the behaviour program ('-': read it from stdin)" },
  steps: { type: 'integer', default: 300, min: 0, max: MAX_STEPS, help: 'how many steps the run lasts' },
  seed: { type: 'integer', default: 0, help: 'picks the arena start pose and the random numbers' },
  arena: { type: 'string', arg: 'name|file', help: 'the arena the robot stands in (start pose, goal colour)' },
  goal: { type: 'string', default: 'marker', choices: ['marker', 'colour', 'none'], help: 'how goal-reached? is sensed' },
  'goal-colour': { type: 'string', default: 'yellow', help: 'with --goal colour: the goal region\'s colour' },
  poll: { type: 'integer', default: 10, min: 1, help: 'ms between two status polls while a move runs' },
  'send-spacing': { type: 'integer', default: 5, min: 0, help: 'least ms between two commands sent' },
  'on-brick': { type: 'boolean', default: false, help: 'upload the program (compiled by nbc) and run it on the brick, no cable in the loop' },
  'on-brick-poll': { type: 'integer', default: 200, min: 1, help: 'with --on-brick: ms between two "still running?" polls' },
  rxe: { type: 'string', arg: 'F.rxe', help: 'with --on-brick: run this executable instead of compiling --program' },
  'file-name': { type: 'string', arg: 'name.rxe', help: 'with --on-brick: the program\'s file name on the brick' },
  ...JSON_OPTION,
};
const UPLOAD_OPTIONS = {
  ...TARGET,
  program: RUN_OPTIONS.program,
  rxe: { type: 'string', arg: 'F.rxe', help: 'upload this executable (instead of compiling --program with nbc)' },
  steps: { type: 'integer', default: 300, min: 1, max: MAX_STEPS, help: 'with --program: how many steps the program runs' },
  goal: RUN_OPTIONS.goal,
  'goal-colour': RUN_OPTIONS['goal-colour'],
  'file-name': { type: 'string', arg: 'name.rxe', help: 'the file name on the brick (default: the program\'s, 15 characters at most)' },
  ...JSON_OPTION,
};
const DRIVE_OPTIONS = { ...TARGET, ...JSON_OPTION };
const EMULATE_OPTIONS = {
  arena: { type: 'string', arg: 'name|file', default: 'maze1', help: 'the arena the emulated robot drives in' },
  name: { type: 'string', arg: 'brick name', repeat: true, help: "the brick name it answers to (at most 15 characters; default NXT); with --bricks, once per brick (default NXT-1, NXT-2, …)" },
  bricks: { type: 'integer', default: 1, min: 1, max: MAX_ROBOTS, help: 'how many bricks, each on its own pty, share the ONE arena: they see and block each other' },
  start: { type: 'string', arg: 'x,y,heading', repeat: true, help: "with --bricks: a brick's start pose (cm, degrees), once per brick in order (else the arena's starts in turn)" },
  ...JSON_OPTION,
  speed: { type: 'number', default: 1, min: 0.1, max: 1000, help: 'how many times faster than a real NXT' },
  ideal: { type: 'boolean', default: false, help: 'the ideal twin: no Bluetooth delays, motors that stop exactly on their goal (docs/nxt.md)' },
  latency: { type: 'number', min: 0, help: `ms each telegram is delayed each way (Bluetooth latency; default ${REALISTIC.latencyMs}, --ideal 0)` },
  jitter: { type: 'number', min: 0, help: `up to this many ms of random extra delay (default ${REALISTIC.jitterMs}, --ideal 0)` },
  turnaround: { type: 'number', min: 0, help: `ms the brick takes to receive again after a reply (default ${REALISTIC.turnaroundMs}, --ideal 0)` },
  'stalling-wheels': { type: 'boolean', default: false, help: 'wheels that stall against a wall instead of slipping (tyres that grip; not with --ideal)' },
  'distance-noise': { type: 'number', default: 0, min: 0, help: 'cm of ultrasonic noise' },
  'colour-noise': { type: 'number', default: 0, min: 0, help: 'noise on the colour sensor\'s RGB readings' },
  battery: { type: 'integer', default: 7800, min: 0, max: 65535, help: 'battery millivolts it reports' },
  seed: { type: 'integer', default: 0, help: 'picks the start pose and the noise' },
};
const SUBCOMMANDS = { list, info, run: runProgram, upload, drive, emulate };

function userError(message) {
  return Object.assign(new Error(message), { userFacing: true });
}

function targetOf(options) {
  const given = ['port', 'name', 'address'].filter((k) => options[k]);
  if (given.length !== 1) throw new UsageError('say which NXT with exactly one of --port P, --name N or --address A');
  return { [given[0]]: options[given[0]] };
}

async function openRobot(options, robotOptions = {}) {
  const { connect } = require('../../nxt-bridge/connect-node');
  const { createNxtRobot } = require('../../nxt-bridge/robot');
  const { link, path } = await connect(targetOf(options), { sendSpacingMs: options['send-spacing'], replyTimeoutMs: options.timeout });
  // Whatever the brick answers during start-up that is not what a brick should (an error status,
  // a short IO map), the user reads one line and the port is let go, so the process ends.
  try {
    const robot = createNxtRobot(link, robotOptions);
    await robot.start();
    return { robot, link, path };
  } catch (err) {
    await link.close('start-up failed').catch(() => {});
    if (err.userFacing && err.code === 'CLOSED') throw err;
    throw userError(`the NXT on ${path} could not be set up: ${err.message}`);
  }
}

async function list(argv, io) {
  const options = parseOptions(argv, LIST_OPTIONS);
  const { listBricks } = require('../../nxt-bridge/connect-node');
  const bricks = await listBricks();
  const nearby = options.bluetooth ? await bluetoothNearby(io) : [];
  if (options.json) {
    io.stdout(JSON.stringify([...bricks, ...nearby]) + '\n');
    return 0;
  }
  if (bricks.length === 0) io.stdout('no serial ports and no running emulators found\n');
  for (const b of bricks) {
    io.stdout(`${b.path.padEnd(28)} ${b.info ? `NXT '${b.info.name}' (${b.info.address})` : `no NXT answered (${b.error})`}${b.kind === 'emulator' ? ' [emulator]' : ''}\n`);
  }
  for (const d of nearby) io.stdout(`${d.path.padEnd(28)} Bluetooth device '${d.name}' (--address ${d.path})\n`);
  return 0;
}

/** Bluetooth devices nearby as list entries; a failed search is said on stderr and lists none. */
async function bluetoothNearby(io) {
  const { discoverBluetooth } = require('../../nxt-bridge/transports/bluetooth-node');
  try {
    return (await discoverBluetooth()).map((d) => ({ path: d.address, kind: 'bluetooth', name: d.name }));
  } catch (err) {
    if (!err.userFacing) throw err;
    io.stderr(`${err.message}\n`);
    return [];
  }
}

async function info(argv, io) {
  const options = parseOptions(argv, INFO_OPTIONS);
  const { connect } = require('../../nxt-bridge/connect-node');
  const { brickInfo } = require('../../nxt-bridge/info');
  const { link, path } = await connect(targetOf(options), { replyTimeoutMs: options.timeout });
  try {
    const i = await brickInfo(link);
    io.stdout(options.json ? JSON.stringify({ path, ...i }) + '\n'
      : `name       ${i.name}\nport       ${path}\naddress    ${i.address}\nfirmware   ${i.firmware} (protocol ${i.protocol})\n` +
        `battery    ${(i.batteryMv / 1000).toFixed(2)} V\nfree flash ${i.freeFlash} bytes\n`);
  } finally {
    await link.close('done');
  }
  return 0;
}

async function readProgram(source, io) {
  const { text, name } = await programArg(source, io);
  return require('../../lang').parse(text, { source: name });
}

const degrees = (h) => ((Math.round(h) % 360) + 360) % 360;

function outcomeText(o) {
  return [
    ...require('../nxt-programs').counterLines(o),
    `pose       x ${o.pose.x.toFixed(1)} cm, y ${o.pose.y.toFixed(1)} cm, heading ${degrees(o.pose.heading)}° (odometry)`,
  ].join('\n') + '\n';
}

/** A link to the brick the options name. */
async function openTarget(options) {
  const { connect } = require('../../nxt-bridge/connect-node');
  const { link } = await connect(targetOf(options), { sendSpacingMs: options['send-spacing'] || 0, replyTimeoutMs: options.timeout });
  return link;
}

async function withLink(options, fn) {
  const link = await openTarget(options);
  try {
    return await fn(link);
  } finally {
    if (!link.closed) await link.close('done');
  }
}

async function upload(argv, io) {
  const options = parseOptions(argv, UPLOAD_OPTIONS);
  const programs = require('../nxt-programs');
  const done = await withLink(options, (link) => programs.upload(link, options, io, readProgram));
  io.stdout(options.json ? `${JSON.stringify(done)}\n` : `${done.fileName}: ${done.bytes} bytes written and verified; ${done.freeFlash} bytes of flash free\n`);
  return 0;
}

async function runProgram(argv, io) {
  const options = parseOptions(argv, RUN_OPTIONS);
  if (options['on-brick']) {
    const programs = require('../nxt-programs');
    return withLink(options, (link) => programs.runUploaded(link, options, io, readProgram, () => openTarget(options)));
  }
  if (options.rxe || options['file-name']) throw new UsageError('--rxe and --file-name only apply with --on-brick');
  if (!options.program) throw new UsageError('--program <file> is required');
  const program = await readProgram(options.program, io);
  const robotOptions = { goal: options.goal, goalColour: options['goal-colour'], pollMs: options.poll };
  if (options.arena) {
    const arena = arenaArg(options.arena);
    robotOptions.startPose = arena.start[Math.abs(options.seed) % arena.start.length];
    if (arena.goal && arena.goal.colour) robotOptions.goalColour = options['goal-colour'] === 'yellow' ? arena.goal.colour : options['goal-colour'];
  }
  const { robot } = await openRobot(options, robotOptions);
  robot.on('battery', (b) => { if (b.low) io.stderr(`warning: NXT battery low (${(b.millivolts / 1000).toFixed(2)} V)\n`); });
  robot.on('disconnected', ({ reason }) => { if (reason !== 'terminated') io.stderr(`NXT disconnected: ${reason}\n`); });
  const onSignal = () => { io.stderr('stopping the robot…\n'); robot.stop(); };
  process.once('SIGINT', onSignal);
  try {
    const outcome = await robot.run(program, {
      steps: options.steps,
      seed: options.seed,
      onStep: options.json ? undefined : (s) => io.stdout(
        `step ${String(s.step).padStart(4)}  ${(s.action + (s.arg !== undefined ? ` ${s.arg}` : '')).padEnd(20)} ` +
        `x ${s.pose.x.toFixed(1).padStart(6)} y ${s.pose.y.toFixed(1).padStart(6)} h ${String(degrees(s.pose.heading)).padStart(3)}°` +
        `${s.sensors.distanceCm !== undefined ? `  distance ${s.sensors.distanceCm}` : ''}${s.bump ? '  BUMP' : ''}\n`),
    });
    await robot.terminate();
    io.stdout(options.json ? JSON.stringify(outcome) + '\n' : outcomeText(outcome));
    return 0;
  } catch (err) {
    await robot.terminate();
    throw Object.assign(err, { userFacing: true, message: `tethered run failed: ${err.message}` });
  } finally {
    process.removeListener('SIGINT', onSignal);
  }
}

const KEYS = {
  w: 'forward', s: 'backward', a: 'turn-left 90', d: 'turn-right 90', b: 'forward-until-bump', ' ': 'stop',
  '\u001b[A': 'forward', '\u001b[B': 'backward', '\u001b[D': 'turn-left 15', '\u001b[C': 'turn-right 15',
};

async function execute(robot, line) {
  const { parseCommandLine } = require('../../nxt-bridge/nxtlogo');
  const { command, arg } = parseCommandLine(line);
  if (command.name === 'connect') throw userError('already connected (connect is what --port/--name does)');
  return { command: command.name, result: await command.run(robot, arg) };
}

async function drive(argv, io) {
  const options = parseOptions(argv, DRIVE_OPTIONS);
  const { robot } = await openRobot(options, { goal: 'none' });
  const show = (r) => io.stdout((options.json ? JSON.stringify(r) : `${r.command}${r.result === undefined ? '' : ` → ${JSON.stringify(r.result)}`}`) + '\n');
  if (!process.stdin.isTTY) {
    // A script of Table 3.1 commands, one per line.
    const lines = (await io.readStdin()).split('\n').map((l) => l.replace(/;.*/, '').trim()).filter(Boolean);
    let failed = 0;
    for (const [i, line] of lines.entries()) {
      try {
        const r = await execute(robot, line);
        show(r);
        if (r.command === 'terminate') return failed ? 1 : 0;
      } catch (err) {
        failed += 1;
        io.stderr(`line ${i + 1}: ${err.message}\n`);
      }
    }
    await robot.terminate();
    return failed ? 1 : 0;
  }
  io.stdout('w/↑ forward, s/↓ backward, a d turn 90°, ← → turn 15°, b forward-until-bump, space stop, q quit\n');
  process.stdin.setRawMode(true);
  process.stdin.setEncoding('utf8');
  return new Promise((resolve) => {
    let busy = false;
    process.stdin.on('data', async (key) => {
      if (key === 'q' || key === '\u0003') {
        process.stdin.setRawMode(false);
        process.stdin.pause();
        await robot.terminate();
        resolve(0);
        return;
      }
      const line = KEYS[key];
      if (!line) return;
      if (line === 'stop') { await robot.stop(); io.stdout('stop\n'); return; }
      if (busy) return; // one move at a time; space preempts
      busy = true;
      try {
        await execute(robot, line);
        const s = await robot.sensors();
        const p = robot.pose;
        io.stdout(`${line.padEnd(20)} x ${p.x.toFixed(1)} y ${p.y.toFixed(1)} h ${degrees(p.heading)}°  distance ${s.distanceCm}  bump ${s.bumped}  colour ${s.colour.name}\n`);
      } catch (err) {
        io.stderr(`${err.message}\n`);
      } finally {
        busy = false;
      }
    });
  });
}

async function emulate(argv, io) {
  const options = parseOptions(argv, EMULATE_OPTIONS);
  const names = options.name || [];
  for (const name of names) {
    if (name.length > 15) throw new UsageError(`--name: a brick name has at most 15 characters, got ${name.length} ('${name}')`);
  }
  const several = options.bricks > 1 || Boolean(options.start);
  if (!several && names.length > 1) throw new UsageError('--name is given once for one brick (several bricks need --bricks N)');
  if (several && names.length !== 0 && names.length !== options.bricks) {
    throw new UsageError(`--bricks ${options.bricks} takes no --name (NXT-1 … NXT-${options.bricks}) or ${options.bricks} of them, got ${names.length}`);
  }
  if (options['stalling-wheels'] && options.ideal) throw new UsageError('--stalling-wheels needs the realistic motors: ideal ones stop exactly on their goal and never stall (leave out --ideal)');
  const { makeProfile } = require('../../sim/profile');
  const { register } = require('../../nxt-bridge/emulator/registry-node');
  const arena = arenaArg(options.arena);
  if (arena.kind !== 'continuous') {
    const { listArenas } = require('../../sim/arenas');
    const usable = listArenas().filter((a) => a.kind === 'continuous').map((a) => a.name);
    throw new UsageError(`--arena: an emulated NXT drives in continuous arenas only; '${arena.name}' is a ${arena.kind} arena (built-in continuous ones: ${usable.join(', ')})`);
  }
  const profile = makeProfile();
  const starts = startsArg(options.start || [], arena, profile, 'brick');
  if (starts.length > options.bricks) throw new UsageError(`--bricks ${options.bricks} takes at most ${options.bricks} --start poses, got ${starts.length}`);
  const noise = { distanceCm: options['distance-noise'], colourRgb: options['colour-noise'] };
  const realism = realismOptions(options.ideal, { latencyMs: options.latency, jitterMs: options.jitter, turnaroundMs: options.turnaround });
  const firmwareOptions = { batteryMv: options.battery, ...realism.firmware };
  let stop;
  let unregister;
  let banner; // printed once Ctrl-C is handled: whoever reads it may stop the emulator at once
  if (several) {
    const { startPtyBricks } = require('../../nxt-bridge/emulator/pty-host-node');
    const bricks = Array.from({ length: options.bricks }, (_, i) => ({ name: names[i] || `NXT-${i + 1}`, start: starts[i] }));
    let emulators;
    try {
      emulators = await startPtyBricks({
        arena, profile, bricks, seed: options.seed, noise, stallAtWalls: options['stalling-wheels'], speed: options.speed, ...realism.host, firmwareOptions,
      });
    } catch (err) {
      if (!err.userFacing) throw err;
      throw new UsageError(err.message); // the bricks do not fit the arena: start poses, names
    }
    const unregisters = emulators.bricks.map((b) => register({ path: b.path, name: b.name, arena: arena.name }));
    unregister = () => unregisters.forEach((fn) => fn());
    stop = emulators.stop;
    const listed = emulators.bricks.map((b) => ({ name: b.name, path: b.path, start: { x: b.start.x, y: b.start.y, heading: b.start.heading || 0 } }));
    banner = options.json ? JSON.stringify({ arena: arena.name, bricks: listed }) + '\n'
      : `${listed.length === 1 ? `1 NXT emulated in ${arena.title}` : `${listed.length} NXTs emulated in one arena, ${arena.title}, seeing and blocking each other`} (Ctrl-C stops):\n` +
        listed.map((b) => `  NXT '${b.name}' on ${b.path}, from ${b.start.x},${b.start.y},${b.start.heading}\n`).join('');
  } else {
    const { createWorld } = require('../../sim/world');
    const { createTwin } = require('../../nxt-bridge/emulator/twin');
    const { startPtyEmulator } = require('../../nxt-bridge/emulator/pty-host-node');
    const name = names[0] || 'NXT';
    const world = createWorld(arena, profile, { seed: options.seed });
    const twin = createTwin({ world, profile, seed: options.seed, noise, stallAtWalls: options['stalling-wheels'] });
    const emulator = await startPtyEmulator({
      speed: options.speed, seed: options.seed, ...realism.host,
      firmwareOptions: { name, twin, devices: twin.devices, ...firmwareOptions },
    });
    unregister = register({ path: emulator.path, name, arena: arena.name });
    stop = emulator.stop;
    banner = options.json ? JSON.stringify({ path: emulator.path, name, arena: arena.name }) + '\n'
      : `NXT '${name}' emulated in ${arena.title} on ${emulator.path} (Ctrl-C stops)\n`;
  }
  const stopped = new Promise((resolve) => {
    const finish = async () => {
      unregister();
      await stop();
      resolve(0);
    };
    process.once('SIGINT', finish);
    process.once('SIGTERM', finish);
  });
  io.stdout(banner);
  return stopped;
}

// Each subcommand's usage comes from its option table, so the help cannot drift from what is parsed.
const SUBCOMMAND_USAGE = [
  ['list [--bluetooth] [--json]', 'serial ports and emulators, with the names of the bricks that answer; Bluetooth devices nearby', LIST_OPTIONS],
  ['info --port P|--name N|--address A [options]', 'name, firmware, battery, free flash', INFO_OPTIONS],
  ['run --port P|--name N --program F [options]', 'play a program tethered, with a live log; refuses when the robot starts on the goal; --on-brick: upload it and run it on the brick', RUN_OPTIONS],
  ['upload --port P|--name N --program F | --rxe F.rxe [options]', 'compile (nbc) and write a program to the brick, verified by reading it back', UPLOAD_OPTIONS],
  ['drive --port P|--name N [options]', 'keyboard driving (or Table 3.1 commands on stdin)', DRIVE_OPTIONS],
  ['emulate [options]', 'an emulated NXT on a pty, until Ctrl-C; --bricks N: N of them in one arena, a pty each', EMULATE_OPTIONS],
];
const USAGE = 'usage: evobot nxt <subcommand> [options]   (docs/nxt.md)\n' +
  SUBCOMMAND_USAGE.map(([synopsis, text, table]) => `\n${formatUsage(`evobot nxt ${synopsis}`, text, table)}`).join('');

async function run(argv, io) {
  const [sub, ...rest] = argv;
  if (sub === 'help' || sub === '--help') {
    io.stdout(USAGE);
    return 0;
  }
  if (!SUBCOMMANDS[sub]) {
    throw new UsageError(`${sub ? `unknown subcommand '${sub}'` : 'a subcommand is needed'}: list, info, run, upload, drive or emulate`);
  }
  if (rest.includes('--help')) {
    const [synopsis, text, table] = SUBCOMMAND_USAGE.find(([syn]) => syn.split(' ')[0] === sub);
    io.stdout(formatUsage(`evobot nxt ${synopsis}`, text, table));
    return 0;
  }
  return SUBCOMMANDS[sub](rest, io);
}

module.exports = { summary, usage: USAGE, run, ownHelp: true };
