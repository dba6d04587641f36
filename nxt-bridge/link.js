'use strict';
// One conversation with a brick over a byte transport: framing, one request in flight at a time
// (replies carry no id, only the opcode), a timeout on every reply, and rate-limited sends (§6:
// the brick takes one telegram per ms and wants a pause after answering). Pure: no Node built-ins.
//
// A transport is {write(Uint8Array) → Promise|void, onData(fn), onClose(fn), close() → Promise|void}.
// A reply that never comes is a TIMEOUT error; when the brick then ignores a keep-alive as well,
// the link closes ('closed' event) and the request fails as CLOSED.
const { encodeRequest, decodeReply, replyKeyOf, expectOk } = require('./codec');
const { frame, createDeframer, usbTransfer } = require('./framing');
const { timeoutError, closedError } = require('./errors');
const { createEmitter } = require('./emitter');
const { systemClock } = require('./clock');

const BT_BURST_LIMIT = 128; // SIZE_OF_INBUF: one burst must fit the brick's receive buffer
const RESCUE_MS = 5000;
const RESCUE_EVERY_MS = 250;

/**
 * @param {object} transport
 * @param {{replyTimeoutMs?: number, sendSpacingMs?: number, turnaroundMs?: number, usb?: boolean, probeSilence?: boolean, clock?: object}} [options]
 *   sendSpacingMs: least time between two sends; turnaroundMs: least time after a reply before the next send;
 *   probeSilence (default true): after a missed reply, ask for a keep-alive and close the link if that goes unanswered too;
 *   clock: what it waits by (clock.js; default the wall clock)
 * @returns link with call(), send(), request(), close() and events 'closed', 'garbage'
 */
function createLink(transport, options = {}) {
  const { replyTimeoutMs = 1000, sendSpacingMs = 5, turnaroundMs = 0, usb = false, probeSilence = true, clock = systemClock } = options;
  const events = createEmitter();
  const deframer = createDeframer();
  let waiting = null; // {op, system, resolve, reject, timer}
  let chain = Promise.resolve(); // serialises every send
  let lastSend = -Infinity;
  let lastReply = -Infinity;
  let closed = null; // the reason, once closed
  const stats = { sent: 0, replies: 0, timeouts: 0, discarded: 0 };

  function onTelegram(telegram) {
    let reply;
    try {
      reply = decodeReply(telegram, waiting ? { system: waiting.system } : {});
    } catch (err) {
      stats.discarded += 1;
      events.emit('garbage', { bytes: telegram, reason: err.message });
      return;
    }
    if (!waiting || reply.op !== waiting.op) {
      stats.discarded += 1; // a late reply to a request that already timed out
      events.emit('garbage', { bytes: telegram, reason: `unexpected reply to opcode 0x${reply.op.toString(16)}` });
      return;
    }
    const w = waiting;
    waiting = null;
    clock.clearTimeout(w.timer);
    lastReply = clock.now();
    stats.replies += 1;
    w.resolve(reply);
  }

  transport.onData((chunk) => {
    const data = chunk instanceof Uint8Array ? chunk : Uint8Array.from(chunk);
    if (usb) onTelegram(data);
    else deframer.push(data).forEach(onTelegram);
  });
  transport.onClose((why) => shutDown(why || 'the port closed'));

  function shutDown(why) {
    if (closed) return;
    closed = why;
    if (waiting) {
      clock.clearTimeout(waiting.timer);
      waiting.reject(closedError(why));
      waiting = null;
    }
    events.emit('closed', why);
  }

  // The brick is gone: close, and let go of the port so that a reconnect can open it again. When it
  // went silent (rather than the port failing), first the last words (a robot's coast) go out
  // reply-less every RESCUE_EVERY_MS for a few seconds: a brick that was only out of range stops
  // its motors as soon as it hears again.
  let lastWords = null;
  async function lose(why, { silent = false } = {}) {
    shutDown(why);
    const bytes = silent && lastWords ? lastWords.map(([name, values]) => frame(encodeRequest(name, values, { reply: false }))) : [];
    for (let waited = 0; bytes.length && waited < RESCUE_MS; waited += RESCUE_EVERY_MS) {
      try {
        for (const b of bytes) await transport.write(b);
      } catch {
        break; // the port itself is gone: nothing can reach the brick
      }
      await clock.sleep(RESCUE_EVERY_MS);
    }
    try {
      await transport.close();
    } catch {
      // already closed
    }
  }

  async function pace() {
    const now = clock.now();
    const wait = Math.max(lastSend + sendSpacingMs, lastReply + turnaroundMs) - now;
    if (wait > 0) await clock.sleep(wait);
  }

  function enqueue(job) {
    const run = chain.then(job);
    chain = run.catch(() => {});
    return run;
  }

  async function write(telegram, timeoutMs) {
    if (closed) throw closedError(closed);
    await pace();
    lastSend = clock.now();
    stats.sent += 1;
    await writeOrClose(usb ? usbTransfer(telegram) : frame(telegram), timeoutMs);
  }

  // A failed write means the device is gone: the link closes, as if the port had reported it. So
  // does a write that never completes (a device that stopped reading): no send may hang.
  async function writeOrClose(bytes, timeoutMs = replyTimeoutMs) {
    let timer;
    const stuck = new Promise((_, reject) => {
      timer = clock.setTimeout(() => reject(new Error(`a write did not complete within ${timeoutMs} ms`)), timeoutMs);
    });
    try {
      await Promise.race([transport.write(bytes), stuck]);
    } catch (err) {
      lose(err.message).catch(() => {});
      throw closedError(err.message);
    } finally {
      clock.clearTimeout(timer);
    }
  }

  // One request and its reply; runs inside the send chain, so nothing else is in flight.
  async function exchange(name, values, timeoutMs) {
    const telegram = encodeRequest(name, values);
    const { op, system } = replyKeyOf(name);
    if (closed) throw closedError(closed);
    const reply = new Promise((resolve, reject) => {
      waiting = {
        op, system, resolve, reject,
        timer: clock.setTimeout(() => {
          waiting = null;
          stats.timeouts += 1;
          deframer.reset(); // whatever half frame is buffered can only be garbage now
          reject(timeoutError(name, timeoutMs));
        }, timeoutMs),
      };
    });
    reply.catch(() => {}); // it may fail while the write is still going; the caller gets it below
    try {
      await write(telegram, timeoutMs); // a request's own timeout covers its write too (file transfers ask for more)
    } catch (err) {
      clock.clearTimeout(waiting && waiting.timer);
      waiting = null;
      throw err;
    }
    return reply;
  }

  // A missed reply may be one lost telegram, or a brick switched off or out of range. A keep-alive
  // tells them apart: if that goes unanswered too, the link is lost and closes (the serial port
  // itself may take many seconds to notice, or never, as with a pty whose far end stopped).
  async function stillAnswers() {
    try {
      await exchange('keepAlive', {}, replyTimeoutMs);
      return true;
    } catch (err) {
      return false;
    }
  }

  /** Sends a command and resolves with its decoded reply {command, status, statusName, ok, values}. */
  function request(name, values = {}, { timeoutMs = replyTimeoutMs } = {}) {
    return enqueue(async () => {
      try {
        return await exchange(name, values, timeoutMs);
      } catch (err) {
        if (err.code === 'TIMEOUT' && closed) throw closedError(closed); // the port went away meanwhile: that is the cause
        if (err.code !== 'TIMEOUT' || !probeSilence || (await stillAnswers())) throw err;
        lose(`the NXT stopped answering: no reply to ${name} within ${timeoutMs} ms, nor to a keep-alive (is it switched on and in range?)`, { silent: true })
          .catch(() => {});
        throw closedError(closed);
      }
    });
  }

  return {
    request,
    /** Sends a command and resolves with its values; a non-success status rejects with NxtStatusError. */
    call: async (name, values, opts) => expectOk(await request(name, values, opts)),
    /** Sends a command with bit 7 set: the brick executes it and does not answer. */
    send: (name, values = {}) => enqueue(() => write(encodeRequest(name, values, { reply: false }))),
    /**
     * Sends several reply-less commands in one write, so they reach the brick together and run on
     * consecutive milliseconds (a synchronised pair must start together). Keep the burst within the
     * brick's 128-byte receive buffer (§6).
     */
    sendBurst: (commands) => enqueue(async () => {
      const frames = commands.map(([name, values]) => frame(encodeRequest(name, values, { reply: false })));
      const total = frames.reduce((n, f) => n + f.length, 0);
      if (usb || total > BT_BURST_LIMIT) {
        for (const [name, values] of commands) await write(encodeRequest(name, values, { reply: false }));
        return;
      }
      if (closed) throw closedError(closed);
      await pace();
      lastSend = clock.now();
      stats.sent += commands.length;
      const burst = new Uint8Array(total);
      let at = 0;
      for (const f of frames) { burst.set(f, at); at += f.length; }
      await writeOrClose(burst);
    }),
    on: events.on,
    stats,
    clock,
    /** Reply-less commands to keep sending for a few seconds once the brick stopped answering. */
    setLastWords(commands) {
      lastWords = commands;
    },
    get closed() { return closed; },
    async close(why = 'closed by the program') {
      shutDown(why);
      await transport.close();
    },
  };
}

module.exports = { createLink };
