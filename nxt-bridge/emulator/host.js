'use strict';
// Puts an emulated firmware behind a byte stream, as the brick's Bluetooth module does: incoming
// bytes are deframed and handed over after the link latency, replies go back framed after latency
// plus jitter. Everything is scheduled in brick milliseconds; start() drives the brick from the
// wall clock (wall-clock.js), runOn(clock) by a virtual clock, and tests can call advance(ms)
// instead for a fully deterministic run. Bricks sharing one arena are driven together through
// their `device` (shared-arena.js).
const { frame, createDeframer } = require('../framing');
const { createRng } = require('../../sim/rng');
const { ceil, max, min } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")
const { driveOnWallClock } = require('./wall-clock');

// A half frame unfinished for this long is dropped (the client went away). Measured in wall ms
// (brick ms / speed): a fast-running brick must not drop a frame the pty merely delivered in two reads.
const STALE_PARTIAL_MS = 200;

/**
 * @param {{createFirmware: function(object): object, firmwareOptions?: object, write: function(Uint8Array),
 *   latencyMs?: number, jitterMs?: number, turnaroundMs?: number, seed?: number, speed?: number}} options
 *   latencyMs/jitterMs: each telegram's delay each way; turnaroundMs: after sending a reply the
 *   brick's Bluetooth module takes this long to switch back to receiving (a telegram arriving
 *   meanwhile waits)
 */
function createEmulatorHost({ createFirmware, firmwareOptions = {}, write, latencyMs = 0, jitterMs = 0, turnaroundMs = 0, seed = 7, speed = 1 }) {
  const rng = createRng(seed);
  const delay = () => latencyMs + (jitterMs > 0 ? rng.next() * jitterMs : 0);
  const inbound = []; // {at, telegram}
  const outbound = []; // {at, bytes}
  const deframer = createDeframer();
  let partialSince = null;
  let driver = null; // the wall clock driving this brick (alone, or with the bricks of its arena)
  let ownDriver = false; // started by start(): stop() ends it
  let lastOutAt = 0;
  let sent = 0; // replies written so far
  let receivingFrom = 0; // brick ms from which the Bluetooth module receives again (turnaround)

  const firmware = createFirmware({
    timeScale: speed,
    ...firmwareOptions,
    onReply(reply) {
      // Replies leave in order: a later one never overtakes an earlier one.
      lastOutAt = max(lastOutAt, firmware.now + delay());
      outbound.push({ at: lastOutAt, bytes: frame(reply) });
    },
  });

  function input(chunk) {
    const telegrams = deframer.push(chunk instanceof Uint8Array ? chunk : Uint8Array.from(chunk));
    partialSince = deframer.buffered > 0 ? (partialSince === null ? firmware.now : partialSince) : null;
    const at = firmware.now + delay();
    for (const telegram of telegrams) inbound.push({ at, telegram });
    if (driver && telegrams.length) driver.wake();
  }

  function tick() {
    while (inbound.length && inbound[0].at <= firmware.now && receivingFrom <= firmware.now) firmware.receive(inbound.shift().telegram);
    firmware.tick();
    while (outbound.length && outbound[0].at <= firmware.now) {
      sent += 1;
      write(outbound.shift().bytes);
      receivingFrom = firmware.now + turnaroundMs;
    }
    if (partialSince !== null && (firmware.now - partialSince) / speed > STALE_PARTIAL_MS) {
      deframer.reset();
      partialSince = null;
    }
  }

  function advance(ms) {
    for (let i = 0; i < ms; i++) tick();
    firmware.flush();
  }

  // How many coming ticks would change nothing but the time: no telegram due in or out (one due
  // in is taken by the tick that starts at or after its time, one due out leaves at the end of the
  // tick that reaches it), no half frame ageing, the firmware quiet.
  function quietFor() {
    if (partialSince !== null) return 0;
    let quiet = firmware.quietFor();
    const t = firmware.now;
    if (inbound.length) quiet = min(quiet, max(0, ceil(max(inbound[0].at, receivingFrom) - t)));
    if (outbound.length) quiet = min(quiet, max(0, ceil(outbound[0].at - t) - 1));
    return quiet;
  }

  // What a clock drives: one brick ms at a time (true when a reply went out), or quiet ms at once.
  const device = {
    tick() {
      const before = sent;
      tick();
      return sent !== before;
    },
    quietFor,
    skip: (ms) => firmware.skip(ms),
    flush: firmware.flush,
  };

  return {
    firmware,
    input,
    advance,
    device,
    /** Drives the brick by a virtual clock (clock.js) instead of the wall clock. */
    runOn: (clock) => clock.attach(device),
    /** The wall clock (wall-clock.js) that drives this brick, when it runs with others: its input wakes that clock. */
    drivenBy(wallDriver) {
      driver = wallDriver;
    },
    start({ intervalMs = 2 } = {}) {
      driver = driveOnWallClock(device, { speed, intervalMs });
      ownDriver = true;
    },
    stop() {
      if (driver && ownDriver) driver.stop();
      driver = null;
    },
  };
}

module.exports = { createEmulatorHost };
