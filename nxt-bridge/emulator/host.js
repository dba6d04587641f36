'use strict';
// Puts an emulated firmware behind a byte stream, as the brick's Bluetooth module does: incoming
// bytes are deframed and handed over after the link latency, replies go back framed after latency
// plus jitter. Everything is scheduled in brick milliseconds; start() drives the brick from the
// wall clock (that is the device, not the simulator), optionally faster (`speed` brick ms per
// wall ms), and tests can call advance(ms) instead for a fully deterministic run.
const { frame, createDeframer } = require('../framing');
const { createRng } = require('../../sim/rng');
const { ceil, floor, max, min } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")

// A half frame unfinished for this long is dropped (the client went away). Measured in wall ms
// (brick ms / speed): a fast-running brick must not drop a frame the pty merely delivered in two reads.
const STALE_PARTIAL_MS = 200;
const MAX_LEAD_MS = 5;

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
  let timer = null;
  let lastWall = 0;
  let owed = 0; // brick ms the wall clock is owed (negative: the brick ran ahead)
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

  // Runs the brick ms the wall clock owes (never more than a second at once: a stalled host skips).
  // `eager` (bytes just arrived) runs up to MAX_LEAD_MS ahead, so an answer (and a short I²C
  // transaction) need not wait for the next timer; the timer then waits until the wall clock caught up.
  function pump(eager) {
    const wall = Date.now();
    owed = min(owed + (wall - lastWall) * speed, 1000);
    lastWall = wall;
    const ticks = floor(owed);
    if (ticks > 0) {
      owed -= ticks;
      advance(ticks);
    }
    while (eager && owed > -MAX_LEAD_MS) {
      owed -= 1;
      tick();
    }
    firmware.flush();
  }

  function input(chunk) {
    const telegrams = deframer.push(chunk instanceof Uint8Array ? chunk : Uint8Array.from(chunk));
    partialSince = deframer.buffered > 0 ? (partialSince === null ? firmware.now : partialSince) : null;
    const at = firmware.now + delay();
    for (const telegram of telegrams) inbound.push({ at, telegram });
    if (timer && telegrams.length) queueMicrotask(() => { if (timer) pump(true); });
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

  return {
    firmware,
    input,
    advance,
    /** Drives the brick by a virtual clock (clock.js) instead of the wall clock. */
    runOn(clock) {
      return clock.attach({
        tick() {
          const before = sent;
          tick();
          return sent !== before; // a reply went out this ms
        },
        quietFor,
        skip: (ms) => firmware.skip(ms),
        flush: firmware.flush,
      });
    },
    start({ intervalMs = 2 } = {}) {
      lastWall = Date.now();
      owed = 0;
      timer = setInterval(() => pump(false), intervalMs);
    },
    stop() {
      clearInterval(timer);
      timer = null;
    },
    /** Forget a half-received frame (the client closed the port). */
    resetInput: () => deframer.reset(),
  };
}

module.exports = { createEmulatorHost };
