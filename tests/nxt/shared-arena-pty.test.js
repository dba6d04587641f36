'use strict';
// `evobot nxt emulate --bricks 2`: two emulated bricks in ONE arena, each on its own real pty,
// driven by two independent clients at once: nxt-python (PyPI, pinned in .ci/run) on one brick,
// our bridge on the other. Each sees the other with its ultrasonic sensor, feels it with its
// bumper, and cannot drive through it.
const { spawn, execFileSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { PYTHON, pythonTest } = require('./support/nxt-python');
const { startEmulatorCli } = require('./support/emulator-cli');
const { connect } = require('../../nxt-bridge/connect-node');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { makeProfile } = require('../../sim/profile');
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

maybe('two bricks in one corridor, one driven by nxt-python and one by the bridge, see, feel and block each other', async () => {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-shared-'));
  // A registry of its own: `nxt list` below asks only these bricks, not other tests' emulators.
  process.env.EVOBOT_NXT_REGISTRY = path.join(dir, 'registry');
  const corridor = path.join(dir, 'corridor.json');
  fs.writeFileSync(corridor, JSON.stringify(CORRIDOR));
  const { child, info } = await startEmulatorCli(['--ideal', '--speed', '10', '--arena', corridor, '--bricks', '2',
    '--name', 'WEST', '--name', 'EAST', '--start', '30,15,0', '--start', '170,15,180']);
  const exited = new Promise((resolve) => child.on('exit', resolve));
  let robot = null;
  let west = null;
  try {
    expect(info.bricks.map((b) => b.name)).toEqual(['WEST', 'EAST']);
    // Two bricks, as two real ones: each its own name and Bluetooth address (GET DEVICE INFO).
    const listed = JSON.parse(execFileSync(process.execPath, [path.join(ROOT, 'bin/evobot.js'), 'nxt', 'list', '--json'], { cwd: ROOT, env: process.env, encoding: 'utf8' }));
    const ours = listed.filter((p) => info.bricks.some((b) => b.path === p.path)).map((p) => [p.info.name, p.info.address]);
    expect(ours.sort()).toEqual([['EAST', '00:16:53:0A:0B:0D'], ['WEST', '00:16:53:0A:0B:0C']]);
    west = pythonClient(info.bricks[0].path);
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
    child.kill('SIGTERM');
    await exited;
    fs.rmSync(dir, { recursive: true, force: true });
  }
}, 120000);
