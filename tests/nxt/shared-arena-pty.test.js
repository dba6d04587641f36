'use strict';
// `evobot nxt emulate --bricks 2`: two emulated bricks in ONE arena, each on its own real pty,
// driven by two independent clients at once: nxt-python (PyPI, pinned in .ci/run) on one brick,
// our bridge on the other. Each sees the other with its ultrasonic sensor, feels it with its
// bumper, and cannot drive through it; nxt-python reads each brick's own name and address. With
// --stalling-wheels, nxt-python sees its wheels stop at a wall and at another brick.
const { spawn, execFileSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { PYTHON, pythonTest } = require('./support/nxt-python');
const { startEmulatorCli } = require('./support/emulator-cli');
const { connect } = require('../../nxt-bridge/connect-node');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { makeProfile } = require('../../sim/profile');
const { createDriveTrain } = require('../../sim/drive-train');
const { CORRIDOR } = require('../support/corridor');

const ROOT = path.join(__dirname, '../..');
const SCRIPT = path.join(__dirname, 'conformance/shared_arena.py');
const maybe = pythonTest('tests/nxt/shared-arena-pty.test.js');

/** The nxt-python client on one brick: ask(command) resolves with its JSON answer. */
function pythonClient(devicePath) {
  const child = spawn(PYTHON, [SCRIPT, devicePath], { cwd: ROOT, env: process.env });
  const waiting = [];
  let buffered = '';
  let stderr = '';
  child.stdout.on('data', (d) => {
    buffered += d;
    const lines = buffered.split('\n');
    buffered = lines.pop();
    for (const line of lines) waiting.shift().resolve(JSON.parse(line));
  });
  child.stderr.on('data', (d) => { stderr += d; });
  child.on('exit', (code) => { while (waiting.length) waiting.shift().reject(new Error(`nxt-python exited (${code}): ${stderr}`)); });
  const ask = (command) => new Promise((resolve, reject) => {
    waiting.push({ resolve, reject });
    child.stdin.write(`${command}\n`);
  });
  const end = () => new Promise((resolve) => {
    child.on('close', (code) => resolve({ code, stderr }));
    child.stdin.end();
  });
  return { ask, end };
}

/**
 * `evobot nxt emulate` in the corridor with `args`, with a registry of its own (`nxt list` then asks
 * only these bricks, not other tests' emulators); stop() ends it and removes its files.
 */
async function emulateInCorridor(args) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-shared-'));
  process.env.EVOBOT_NXT_REGISTRY = path.join(dir, 'registry');
  const corridor = path.join(dir, 'corridor.json');
  fs.writeFileSync(corridor, JSON.stringify(CORRIDOR));
  const { child, info } = await startEmulatorCli(['--arena', corridor, '--bricks', '2', ...args]);
  const exited = new Promise((resolve) => child.on('exit', resolve));
  const stop = async () => {
    child.kill('SIGTERM');
    await exited;
    fs.rmSync(dir, { recursive: true, force: true });
  };
  return { info, stop };
}

maybe('two bricks in one corridor, one driven by nxt-python and one by the bridge, see, feel and block each other', async () => {
  const { info, stop } = await emulateInCorridor(['--ideal', '--speed', '10',
    '--name', 'WEST', '--name', 'EAST', '--start', '30,15,0', '--start', '170,15,180']);
  let robot = null;
  let west = null;
  try {
    expect(info.bricks.map((b) => b.name)).toEqual(['WEST', 'EAST']);
    // Two bricks, as two real ones: each its own name and Bluetooth address (GET DEVICE INFO).
    const listed = JSON.parse(execFileSync(process.execPath, [path.join(ROOT, 'bin/evobot.js'), 'nxt', 'list', '--json'], { cwd: ROOT, env: process.env, encoding: 'utf8' }));
    const ours = listed.filter((p) => info.bricks.some((b) => b.path === p.path)).map((p) => [p.info.name, p.info.address]);
    expect(ours.sort()).toEqual([['EAST', '00:16:53:0A:0B:0D'], ['WEST', '00:16:53:0A:0B:0C']]);
    // The same as nxt-python reads it, on each brick (EAST's client leaves before the bridge connects).
    const east = pythonClient(info.bricks[1].path);
    expect(await east.ask('info')).toEqual({ name: 'EAST', address: '00:16:53:0A:0B:0D' });
    expect((await east.end()).code).toBe(0);
    west = pythonClient(info.bricks[0].path);
    expect(await west.ask('info')).toEqual({ name: 'WEST', address: '00:16:53:0A:0B:0C' });
    const { link } = await connect({ port: info.bricks[1].path }, { replyTimeoutMs: 5000 });
    robot = createNxtRobot(link, { profile: makeProfile(), startPose: info.bricks[1].start, goal: 'none' });
    await robot.start();

    // 140 cm apart, centre to centre: each sensor (8 cm ahead) sees the other body's near side, not
    // the far wall (162 cm away from EAST's sensor).
    expect(await west.ask('read')).toEqual({ distance: 124, touch: false });
    expect(await robot.ultrasonicData()).toBe(124);

    // EAST drives until its bumper meets WEST's front: both feel it, both see nothing between.
    await robot.forwardUntilBump();
    expect(await robot.bumpData()).toBe(true);
    expect(await robot.ultrasonicData()).toBe(0);
    expect(await west.ask('read')).toEqual({ distance: 0, touch: true });

    // WEST's wheels push into EAST for a while: they turn (slipping), but WEST does not get through.
    const pushed = await west.ask('push 0.5');
    expect(Math.min(...pushed.tacho)).toBeGreaterThan(100);
    expect(await west.ask('read')).toEqual({ distance: 0, touch: true });
    expect(await robot.ultrasonicData()).toBe(0); // EAST still sees WEST right in front, not the far wall
    expect(await robot.bumpData()).toBe(true);
  } finally {
    if (robot) await robot.terminate().catch(() => {});
    if (west) expect((await west.end()).code).toBe(0);
    await stop();
  }
}, 120000);

// `--stalling-wheels` as an independent client sees it: a brick driving into the corridor's end
// 22 cm ahead stops there, and GETOUTPUTSTATE's tacho counts stop with it while the motors still
// run at their power (slipping wheels would count on); a second brick driving after it stops the
// same way at the first one's back, 56 cm ahead: another robot is a wall to the wheels too.
maybe('with --stalling-wheels, nxt-python driving bricks into a wall and into another brick reads their tacho counts stop there', async () => {
  const { info, stop } = await emulateInCorridor(['--stalling-wheels', '--speed', '10', '--start', '30,15,180', '--start', '80,15,180']);
  const clients = [];
  // Synchronised, the two wheels turn alike; their mean is the body's travel along its line.
  const train = createDriveTrain(makeProfile());
  const expectStalledAfter = async (client, cm) => {
    const { tacho, running, still } = await client.ask('stall');
    expect({ running, still }).toEqual({ running: true, still: true });
    // (in cm; the wheels stop within a degree or so either side of the contact)
    const travel = train.cmOfWheelDeg((tacho[0] + tacho[1]) / 2);
    expect(travel).toBeGreaterThan(cm - 0.2);
    expect(travel).toBeLessThan(cm + 1);
    expect(await client.ask('read')).toMatchObject({ touch: true });
  };
  try {
    clients.push(pythonClient(info.bricks[0].path));
    await expectStalledAfter(clients[0], 22); // 30 cm from the wall, less the body's 8 cm radius
    clients.push(pythonClient(info.bricks[1].path));
    await expectStalledAfter(clients[1], 56); // from x 80 to the first body's back at 8 + 16
  } finally {
    for (const client of clients) expect((await client.end()).code).toBe(0);
    await stop();
  }
}, 120000);
