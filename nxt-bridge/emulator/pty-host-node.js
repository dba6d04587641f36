'use strict';
// Serves an emulated NXT on a pseudo-terminal pair made by socat (§9.10): the emulator owns one
// end through `serialport`, a client opens the other exactly as it would open /dev/rfcomm0.
// The client side has `ignoreeof`, so a client may close and reopen the device while we serve.
// Several bricks of one arena (startPtyBricks) get a pty pair each and run in lockstep.
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { SerialPort } = require('serialport');
const { createEmulatorHost } = require('./host');
const { createFirmware } = require('./firmware');
const { createSharedArena } = require('./shared-arena');
const { NxtLinkError } = require('../errors');

// Runs socat with our arguments and ends it when stdin closes (the emulator ended, however).
const WATCHDOG = 'command -v socat >/dev/null || exit 127; socat "$@" & pid=$!; cat >/dev/null; kill $pid 2>/dev/null; wait $pid; exit 0';

function waitFor(check, timeoutMs, what) {
  return new Promise((resolve, reject) => {
    const started = Date.now();
    const timer = setInterval(() => {
      if (check()) {
        clearInterval(timer);
        resolve();
      } else if (Date.now() - started > timeoutMs) {
        clearInterval(timer);
        reject(new NxtLinkError(`timed out waiting for ${what}`, 'PTY_FAILED'));
      }
    }, 10);
  });
}

/**
 * A pty pair made by socat in `dir`: the brick's end opened as a serial port, the client's end at
 * `path` (dir/nxt). close() lets go of the port and ends socat.
 * @returns {Promise<{path: string, port: SerialPort, socatPid: number, close: function(): Promise}>}
 */
async function openPtyPair(dir) {
  const brickSide = path.join(dir, 'brick');
  const clientSide = path.join(dir, 'nxt');
  // socat never outlives us, however we end (even kill -9): a shell holds it and ends it as soon as
  // its stdin, a pipe from this process, closes.
  const socat = spawn('sh', ['-c', WATCHDOG, 'sh', '-d', '-d', `pty,raw,echo=0,link=${brickSide}`, `pty,raw,echo=0,link=${clientSide},ignoreeof`], {
    stdio: ['pipe', 'ignore', 'pipe'],
  });
  let socatError = null;
  let socatLog = '';
  socat.stderr.on('data', (d) => { socatLog = (socatLog + d).slice(-2000); });
  socat.stdin.on('error', () => {}); // the watchdog already gone: nothing to end
  socat.on('error', (err) => { socatError = err.message; });
  let socatExited = false;
  socat.on('exit', (code) => {
    socatExited = true;
    if (code === 127) socatError = 'socat is not installed (apt-get install socat)';
  });
  try {
    await waitFor(() => socatError || socatExited || (fs.existsSync(brickSide) && fs.existsSync(clientSide)), 5000, 'socat to create the pty pair');
  } catch (err) {
    socat.stdin.end();
    throw err;
  }
  if (socatError || socatExited) {
    throw new NxtLinkError(`cannot make a pty pair: ${socatError || `socat exited: ${socatLog.trim()}`}`, 'PTY_FAILED');
  }
  const port = new SerialPort({ path: brickSide, baudRate: 115200, autoOpen: false });
  await new Promise((resolve, reject) => port.open((err) => (err ? reject(err) : resolve())));
  port.on('error', () => {}); // the client side going away is not our failure
  async function close() {
    if (port.isOpen) await new Promise((resolve) => port.close(() => resolve()));
    if (!socatExited) {
      const gone = new Promise((resolve) => socat.once('exit', resolve));
      socat.stdin.end(); // the watchdog ends socat, then itself
      await gone;
    }
  }
  return { path: clientSide, port, socatPid: socat.pid, close };
}

/** A host (host.js) behind a pty pair: the port's bytes go in, the replies go out. */
function hostOnPty(pair, options) {
  const host = createEmulatorHost({
    createFirmware,
    firmwareOptions: options.firmwareOptions,
    latencyMs: options.latencyMs,
    jitterMs: options.jitterMs,
    turnaroundMs: options.turnaroundMs,
    speed: options.speed,
    seed: options.seed,
    write: (bytes) => { if (pair.port.isOpen) pair.port.write(Buffer.from(bytes)); },
  });
  pair.port.on('data', (chunk) => host.input(new Uint8Array(chunk)));
  return host;
}

/**
 * @param {{firmwareOptions?: object, latencyMs?: number, jitterMs?: number, speed?: number, seed?: number, dir?: string}} options
 * @returns {Promise<{path: string, host: object, stop: function(): Promise}>}
 */
async function startPtyEmulator(options = {}) {
  const dir = options.dir || fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-nxt-'));
  const pair = await openPtyPair(dir);
  const host = hostOnPty(pair, options);
  host.start();

  let stopped = false;
  async function stop() {
    if (stopped) return;
    stopped = true;
    host.stop();
    await pair.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
  return { path: pair.path, host, stop, socatPid: pair.socatPid };
}

/**
 * Several emulated bricks in one arena (shared-arena.js), each on its own pty pair, all in lockstep
 * on the wall clock.
 * @param {{arena: object, profile?: object, bricks: Array<{name, start?}>, seed?: number, noise?: object,
 *   stallAtWalls?: boolean, firmwareOptions?: object, latencyMs?, jitterMs?, turnaroundMs?, speed?: number}} options
 *   firmwareOptions: for every brick (each one answers to its own name)
 * @returns {Promise<{bricks: Array<{name, colour, start, path, host}>, stop: function(): Promise}>}
 */
async function startPtyBricks({ arena, profile, bricks, seed = 0, noise, stallAtWalls, firmwareOptions = {}, ...hostOptions }) {
  const shared = createSharedArena({ arena, profile, seed, noise, stallAtWalls });
  const members = bricks.map((b) => shared.join(b)); // all placed before any pty is made
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-nxt-'));
  const made = [];
  try {
    for (const [i, member] of members.entries()) {
      const brickDir = path.join(dir, String(i + 1));
      fs.mkdirSync(brickDir);
      const pair = await openPtyPair(brickDir);
      const host = hostOnPty(pair, {
        ...hostOptions, seed, firmwareOptions: { ...firmwareOptions, ...member.firmware },
      });
      member.attach(host);
      made.push({ member, pair, host });
    }
  } catch (err) {
    await Promise.all(made.map(({ pair }) => pair.close()));
    fs.rmSync(dir, { recursive: true, force: true });
    throw err;
  }
  shared.start({ speed: hostOptions.speed });

  let stopped = false;
  async function stop() {
    if (stopped) return;
    stopped = true;
    shared.stop();
    await Promise.all(made.map(({ pair }) => pair.close()));
    fs.rmSync(dir, { recursive: true, force: true });
  }
  return {
    bricks: made.map(({ member, pair, host }) => ({ name: member.name, colour: member.colour, start: member.start, path: pair.path, host })),
    stop,
  };
}

module.exports = { startPtyEmulator, startPtyBricks, waitFor };
