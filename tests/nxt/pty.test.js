'use strict';
// The bridge against the emulator over a real pseudo-terminal pair (socat) through `serialport`,
// and the CLI end to end: `evobot nxt emulate` + `evobot nxt run` against `evobot run`.
const { spawn } = require('child_process');
const { haveSocat: socatInstalled } = require('./support/socat');
const { startEmulatorCli } = require('./support/emulator-cli');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { SerialPort } = require('serialport');
const lang = require('../../lang');
const { startPtyEmulator } = require('../../nxt-bridge/emulator/pty-host-node');
const { connect } = require('../../nxt-bridge/connect-node');
const { register } = require('../../nxt-bridge/emulator/registry-node');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { createTwin } = require('../../nxt-bridge/emulator/twin');

// The pty and emulator tests talk to a brick running on the wall clock: generous timeouts for loaded machines.
jest.setTimeout(30000);

const ROOT = path.join(__dirname, '../..');
const EVOBOT = path.join(ROOT, 'bin/evobot.js');
const haveSocat = socatInstalled();

if (!haveSocat && process.env.CI === 'true') {
  test('socat is installed (CI must run the pty tests)', () => {
    throw new Error('socat is missing: .ci/run installs it (apt-get install socat)');
  });
}
const withPty = haveSocat ? describe : describe.skip;

const registry = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-nxt-registry-'));
process.env.EVOBOT_NXT_REGISTRY = registry;
afterAll(() => fs.rmSync(registry, { recursive: true, force: true }));

function rawPort(p) {
  return new Promise((resolve, reject) => {
    const port = new SerialPort({ path: p, baudRate: 115200 }, (err) => (err ? reject(err) : resolve(port)));
  });
}

withPty('over a pty', () => {
  let emulator;
  afterEach(async () => {
    if (emulator) await emulator.stop();
    emulator = null;
  });

  test('GET DEVICE INFO through serialport; the client may close and reopen the device', async () => {
    emulator = await startPtyEmulator({ firmwareOptions: { name: 'PTY' } });
    for (let i = 0; i < 2; i++) {
      const { link } = await connect({ port: emulator.path }, { sendSpacingMs: 0 });
      expect((await link.call('getDeviceInfo')).name).toBe('PTY');
      await link.close();
    }
  });

  test('garbage and truncated frames do not crash the emulator; it answers the next good request', async () => {
    emulator = await startPtyEmulator({ speed: 5 });
    const port = await rawPort(emulator.path);
    const replies = [];
    port.on('data', (d) => replies.push(...d));
    port.write(Buffer.from([0x03, 0x00, 0x07, 0x7f, 0x01, 0x00, 0x00])); // unknown type, then a bare zero-length frame
    port.write(Buffer.from([0x09, 0x00, 0x00, 0x04])); // a frame cut short: dropped after 200 brick ms
    // Bytes that arrive while the half frame is pending complete it (as on the brick), so the
    // client retries until the emulator has resynchronised.
    for (let i = 0; i < 20 && replies.length === 0; i++) {
      await new Promise((r) => setTimeout(r, 150));
      port.write(Buffer.from([0x02, 0x00, 0x00, 0x0b]));
      await new Promise((r) => setTimeout(r, 50));
    }
    expect(replies.slice(0, 7)).toEqual([0x05, 0x00, 0x02, 0x0b, 0x00, 0x78, 0x1e]);
    await new Promise((r) => port.close(r));
  });

  test('replies later than the timeout, even to the keep-alive probe: an error naming the request, the link closed, no hang', async () => {
    emulator = await startPtyEmulator({ latencyMs: 400 });
    const { link } = await connect({ port: emulator.path }, { sendSpacingMs: 0, replyTimeoutMs: 150 });
    const err = await link.call('getBatteryLevel').catch((e) => e);
    expect(err).toMatchObject({ code: 'CLOSED', message: expect.stringMatching(/stopped answering: no reply to getBatteryLevel within 150 ms/) });
    expect(link.closed).toMatch(/stopped answering/);
    await link.close();
  });

  test('connect by brick name asks every candidate for GET DEVICE INFO', async () => {
    emulator = await startPtyEmulator({ firmwareOptions: { name: 'ROVER' } });
    const unregister = register({ path: emulator.path, name: 'ROVER' });
    try {
      const { link, path: found } = await connect({ name: 'rover' }, { sendSpacingMs: 0 }, { probeTimeoutMs: 300 });
      expect(found).toBe(emulator.path);
      await link.close();
      await expect(connect({ name: 'SPIRIT' }, {}, { probeTimeoutMs: 300 })).rejects.toThrow(/no NXT named 'SPIRIT' answered \(found 'ROVER' on /);
    } finally {
      unregister();
    }
  });

  // Issue 15 point 8: a brick that answers errors while `nxt run` sets it up.
  test.each([
    ['READ IO MAP answers 0x8A', (c, r) => (c === 'ioMapRead' ? Uint8Array.of(2, 0x94, 0x8a) : r), /undefined error \(status 0x8A UNDEFINED_ERROR\)/],
    ['READ IO MAP answers 0xBE', (c, r) => (c === 'ioMapRead' ? Uint8Array.of(2, 0x94, 0xbe) : r), /status 0xBE UNKNOWN_COMMAND/],
    ['READ IO MAP answers 10 bytes', (c, r) => (c === 'ioMapRead' ? r.subarray(0, 19) : r), /READ IO MAP \(the wheels\) with 10 bytes, expected 96/],
    ['SET INPUT MODE answers 0xC0', (c, r) => (c === 'setInputMode' ? Uint8Array.of(2, 0x05, 0xc0) : r), /status 0xC0 ILLEGAL_VALUE/],
  ])('nxt run against a brick whose %s: one clear line, the port let go, exit 1', async (what, tamper, message) => {
    emulator = await startPtyEmulator({ speed: 5, firmwareOptions: { tamper } });
    const r = await evobot(['nxt', 'run', '--port', emulator.path, '--program', path.join(ROOT, 'examples/maze3-solution.txt'), '--timeout', '2000']);
    expect(r.code).toBe(1);
    const lines = r.stderr.trim().split('\n');
    expect(lines).toHaveLength(1);
    expect(lines[0]).toMatch(/^evobot nxt: the NXT on .* could not be set up: /);
    expect(lines[0]).toMatch(message);
  });

  test('the readable answer says one brick placed with --start as one NXT, with its pty and pose', async () => {
    const child = spawn(process.execPath, [EVOBOT, 'nxt', 'emulate', '--start', '30,15'], { cwd: ROOT, env: process.env });
    const exited = new Promise((resolve) => child.on('exit', resolve));
    const said = await new Promise((resolve, reject) => {
      let out = '';
      child.stdout.on('data', (d) => {
        out += d;
        if (out.split('\n').length > 2) resolve(out);
      });
      child.on('exit', () => reject(new Error(`nxt emulate exited: ${out}`)));
    });
    child.kill('SIGINT');
    expect(await exited).toBe(0);
    expect(said).toMatch(/^1 NXT emulated in Maze I \(Ctrl-C stops\):\n {2}NXT 'NXT-1' on \/\S+, from 30,15,0\n$/);
  });

  test('issue 15 point 7: socat never outlives the emulator, even one killed with SIGKILL', async () => {
    const { child, info } = await startEmulatorCli(['--arena', 'maze1', '--name', 'KILLED']);
    const holding = () => fs.readdirSync('/proc').filter((d) => /^\d+$/.test(d)).filter((pid) => {
      try {
        return fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes(info.path) && fs.readFileSync(`/proc/${pid}/comm`, 'utf8').trim() === 'socat';
      } catch {
        return false;
      }
    });
    expect(holding()).toHaveLength(1);
    child.kill('SIGKILL');
    for (let i = 0; i < 100 && holding().length; i++) await new Promise((r) => setTimeout(r, 50));
    expect(holding()).toEqual([]);
  });

  test('the emulator going away mid-run: the run fails with a clear error within seconds', async () => {
    const profile = makeProfile();
    const world = createWorld(getArena('maze1'), profile, { seed: 0 });
    const twin = createTwin({ world, profile });
    emulator = await startPtyEmulator({ speed: 5, firmwareOptions: { twin, devices: twin.devices } });
    // A loaded machine may stall the emulator's wall-clock pump for a second before step 3: a reply
    // that late must not fail the run as a TIMEOUT before the emulator is switched off.
    const { link } = await connect({ port: emulator.path }, { sendSpacingMs: 0, replyTimeoutMs: 5000 });
    const robot = createNxtRobot(link, { profile, pollMs: 2 });
    await robot.start();
    const lost = [];
    robot.on('disconnected', (e) => lost.push(e.reason));
    // Switched off during step 3, however fast or slow the machine runs the steps.
    const run = robot.run(lang.parse('forward left'), { steps: 300, onStep: ({ step }) => step === 3 && emulator.stop() });
    // Either the pty's hang-up arrives first, or the request in flight and the keep-alive probe go
    // unanswered first: both close the link.
    const err = await run.catch((e) => e);
    expect(err).toMatchObject({ userFacing: true, code: 'CLOSED' });
    expect(lost).toHaveLength(1);
    expect(lost[0]).toMatch(/went away|closed|failed|did not complete|stopped answering/);
  });
});

function evobot(args, { input } = {}) {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, [EVOBOT, ...args], { cwd: ROOT, env: process.env });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => { stdout += d; });
    child.stderr.on('data', (d) => { stderr += d; });
    child.on('close', (code) => resolve({ code, stdout, stderr }));
    child.stdin.end(input || '');
  });
}

function stopCli(child) {
  return new Promise((resolve) => {
    child.removeAllListeners('exit');
    child.on('exit', (code) => resolve(code));
    child.kill('SIGTERM');
  });
}

withPty('the evobot nxt CLI', () => {
  // The full run (400 steps, the goal at step 326): sim and robot share the drive train,
  // so every counter matches exactly (docs/nxt.md "What same outcome means").
  test('nxt emulate + nxt run play the Maze III solution with the outcome of evobot run', async () => {
    const { child, info } = await startEmulatorCli(['--arena', 'maze3', '--speed', '50', '--name', 'MAZER', '--ideal']);
    let exitCode;
    try {
      await playMazeIII(info);
    } finally {
      exitCode = await stopCli(child);
    }
    expect(exitCode).toBe(0);
    expect(fs.existsSync(info.path)).toBe(false); // the emulator removed its links
  }, 240000);

  // Issue 10: the same run with the program on the brick: uploaded, started, its result file read.
  const nbcFound = require('../../nxc/compile-node').findNbc().found;
  (nbcFound ? test : test.skip)('nxt upload + nxt run --on-brick: the Maze III solution runs on the emulated VM with evobot run\'s counters', async () => {
    // The realistic brick (its motors run on and coast): the program on it masters them, as on a real one.
    const { child, info } = await startEmulatorCli(['--arena', 'maze3', '--speed', '100']);
    const program = path.join(ROOT, 'examples/maze3-solution.txt');
    try {
      const uploaded = await evobot(['nxt', 'upload', '--port', info.path, '--program', program, '--goal', 'marker', '--json']);
      expect(uploaded.code).toBe(0);
      expect(JSON.parse(uploaded.stdout)).toMatchObject({ fileName: 'maze3-solution.rxe' });
      const [onBrick, simulated] = await Promise.all([
        evobot(['nxt', 'run', '--port', info.path, '--program', program, '--on-brick', '--on-brick-poll', '50', '--json', '--timeout', '10000']),
        evobot(['run', '--arena', 'maze3', '--program', program, '--json']),
      ]);
      expect(onBrick.stderr).toBe('');
      expect(onBrick.code).toBe(0);
      const fields = ({ goalReached, steps, maxSteps, moves, turns, obstaclesDetected, bumps, fitness }) =>
        ({ goalReached, steps, maxSteps, moves, turns, obstaclesDetected, bumps, maze: fitness.maze });
      expect(fields(JSON.parse(onBrick.stdout))).toEqual(fields(JSON.parse(simulated.stdout)));
    } finally {
      await stopCli(child);
    }
  }, 240000);

  async function playMazeIII(info) {
    expect(info).toMatchObject({ name: 'MAZER', arena: 'maze3' });
    const program = path.join(ROOT, 'examples/maze3-solution.txt');
    const [tethered, simulated] = await Promise.all([
      evobot(['nxt', 'run', '--port', info.path, '--program', program, '--arena', 'maze3', '--json', '--steps', '400',
        '--send-spacing', '0', '--poll', '2', '--timeout', '10000']),
      evobot(['run', '--arena', 'maze3', '--program', program, '--json', '--steps', '400']),
    ]);
    expect(tethered.stderr).toBe('');
    const nxt = JSON.parse(tethered.stdout);
    const sim = JSON.parse(simulated.stdout);
    for (const key of ['goalReached', 'steps', 'moves', 'turns', 'obstaclesDetected', 'bumps']) expect([key, nxt[key]]).toEqual([key, sim[key]]);
    expect(nxt.fitness.maze).toBe(sim.fitness.maze);
    expect(sim).toMatchObject({ goalReached: true, steps: 326 });
    // The CLI reports odometry (RotationCount dead reckoning): within 2 cm and 0.5° of the simulated end
    // pose (the run bumps twice, and wheels that slip against a wall still count: 1.3 cm off).
    const [x, y, heading] = sim.path[sim.path.length - 1];
    expect(sim.bumps).toBe(2);
    expect(Math.hypot(nxt.pose.x - x, nxt.pose.y - y)).toBeLessThan(2);
    expect(Math.abs(((nxt.pose.heading - heading + 540) % 360) - 180)).toBeLessThan(0.5);
  }

  test('nxt info, nxt list and a nxt drive script of Table 3.1 commands', async () => {
    const { child, info } = await startEmulatorCli(['--arena', 'maze1', '--speed', '20', '--name', 'DRIVER']);
    try {
      const i = await evobot(['nxt', 'info', '--port', info.path, '--json']);
      expect(JSON.parse(i.stdout)).toMatchObject({ name: 'DRIVER', firmware: '1.29', batteryMv: 7800, freeFlash: 122112 });
      const l = await evobot(['nxt', 'list', '--json']);
      expect(JSON.parse(l.stdout).find((b) => b.path === info.path)).toMatchObject({ kind: 'emulator', info: { name: 'DRIVER' } });
      const script = ['forward', 'turn-left 90', 'turn-right 90', 'backward', 'bump-data', 'ultrasonic-data', 'colour-data',
        'angle-data', 'tacho-data', 'moving', 'forward-until-bump', 'bump-data', 'stop', 'get-errors', 'fly', 'terminate'].join('\n');
      const d = await evobot(['nxt', 'drive', '--port', info.path, '--json', '--timeout', '5000'], { input: script });
      const lines = d.stdout.trim().split('\n').map((s) => JSON.parse(s));
      expect(lines.map((r) => r.command)).toEqual(['forward', 'turn-left', 'turn-right', 'backward', 'bump-data',
        'ultrasonic-data', 'colour-data', 'angle-data', 'tacho-data', 'moving', 'forward-until-bump', 'bump-data', 'stop',
        'get-errors', 'terminate']);
      const result = (name, n = 0) => lines.filter((r) => r.command === name)[n].result;
      expect(result('bump-data')).toBe(false);
      expect(result('bump-data', 1)).toBe(true);
      expect(typeof result('ultrasonic-data')).toBe('number');
      expect(result('colour-data')).toHaveProperty('name');
      expect(result('moving')).toBe(false);
      expect(d.stderr).toMatch(/line 15: unknown command 'fly'/);
      expect(d.code).toBe(1);
    } finally {
      await stopCli(child);
    }
  }, 90000);

  test('nxt run refuses to start when the robot is already on the goal before step 1', async () => {
    const { child, info } = await startEmulatorCli(['--arena', 'maze1', '--speed', '20', '--name', 'ONGOAL']);
    try {
      // The floor the robot starts on is its "goal" colour: the goal is reached before any step.
      const floor = await evobot(['nxt', 'drive', '--port', info.path, '--json', '--timeout', '5000'], { input: 'colour-data\nterminate\n' });
      const colour = JSON.parse(floor.stdout.trim().split('\n')[0]).result.name;
      const r = await evobot(['nxt', 'run', '--port', info.path, '--program', path.join(ROOT, 'examples/maze3-solution.txt'),
        '--goal', 'colour', '--goal-colour', colour, '--timeout', '5000']);
      expect(r.code).toBe(1);
      expect(r.stderr).toMatch(/the goal is already reached before step 1: put the robot back on the arena's start/);
      expect(r.stdout).not.toMatch(/steps +0/);
    } finally {
      await stopCli(child);
    }
  }, 90000);

  test('usage errors exit 2 with a clear message', async () => {
    expect(await evobot(['nxt'])).toMatchObject({ code: 2, stderr: expect.stringMatching(/a subcommand is needed/) });
    expect(await evobot(['nxt', 'help'])).toMatchObject({ code: 0, stdout: expect.stringMatching(/^usage: evobot nxt/) });
    // Issue 9 point 13: a subcommand's --help is that subcommand's usage only.
    const emulateHelp = await evobot(['nxt', 'emulate', '--help']);
    expect(emulateHelp).toMatchObject({ code: 0, stdout: expect.stringMatching(/^usage: evobot nxt emulate \[options\]\n/) });
    expect(emulateHelp.stdout).toMatch(/--ideal/);
    expect(emulateHelp.stdout).not.toMatch(/evobot nxt (list|info|run|drive)/);
    expect(await evobot(['nxt', 'emulate', '--ideal', '--stalling-wheels']))
      .toMatchObject({ code: 2, stderr: expect.stringMatching(/--stalling-wheels needs the realistic motors/) });
    // A stray word is refused, not ignored: a switch takes no value.
    expect(await evobot(['nxt', 'emulate', '--stalling-wheels', 'yes']))
      .toMatchObject({ code: 2, stderr: expect.stringMatching(/^evobot nxt: unexpected argument 'yes'\n$/) });
    expect(await evobot(['nxt', 'info', '--port', '/nonexistent/tty', 'now'])).toMatchObject({ code: 2, stderr: expect.stringMatching(/unexpected argument 'now'/) });
    // One brick or several, a grid arena is the same usage error, naming the arenas that work.
    for (const bricks of ['1', '3']) {
      expect(await evobot(['nxt', 'emulate', '--arena', 'santa-fe', '--bricks', bricks]))
        .toMatchObject({ code: 2, stderr: expect.stringMatching(/--arena: an emulated NXT drives in continuous arenas only; 'santa-fe' is a grid arena \(built-in continuous ones: maze1, /) });
    }
    expect(await evobot(['nxt', 'emulate', '--bricks', '2', '--start', '30,15', '--start', '20,100']))
      .toMatchObject({ code: 2, stderr: expect.stringMatching(/--start '20,100' \(brick 2\): a body of 8 cm radius there touches a wall or an obstacle/) });
    expect(await evobot(['nxt', 'run', '--port', '/dev/null', '--program', 'missing.txt']))
      .toMatchObject({ code: 1, stderr: expect.stringMatching(/cannot read program file 'missing.txt': no such file/) });
    expect(await evobot(['nxt', 'info'])).toMatchObject({ code: 2, stderr: expect.stringMatching(/exactly one of --port P, --name N or --address A/) });
    expect(await evobot(['nxt', 'info', '--port', '/nonexistent/tty'])).toMatchObject({ code: 1, stderr: expect.stringMatching(/cannot open serial port \/nonexistent\/tty/) });
    // No adapter here (or no native module on a machine without libbluetooth): a clear error either way.
    expect(await evobot(['nxt', 'info', '--address', '00:16:53:01:02:03'])).toMatchObject({ code: 1, stderr: expect.stringMatching(/cannot connect to the NXT at 00:16:53:01:02:03 over Bluetooth|bluetooth-serial-port, which (is not installed|could not load)/) });
  }, 30000);
});
