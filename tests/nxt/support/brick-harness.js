'use strict';
// Drives an emulated firmware on its simulated clock: send a request, tick, collect the reply.
const { createFirmware } = require('../../../nxt-bridge/emulator/firmware');
const { encodeRequest, decodeReply } = require('../../../nxt-bridge/codec');

// A program the VM runs until it is stopped (NXC's idle loop, compiled by nbc).
const PROGRAM = require('fs').readFileSync(require('path').join(__dirname, '../fixtures/idle.rxe'));

function createHarness(options = {}) {
  const replies = [];
  // Ideal motors unless a test asks for the realistic ones: exact counts to assert on.
  const fw = createFirmware({ idealMotors: true, ...options, onReply: (r) => replies.push(r) });
  return {
    fw,
    replies,
    /** Sends raw telegram bytes, runs one tick, returns the reply telegram or null. */
    raw(telegram) {
      replies.length = 0;
      fw.receive(telegram);
      fw.tick();
      return replies.length ? replies[0] : null;
    },
    /** Sends a command and returns the decoded reply (or null for reply-less sends). */
    call(name, values = {}, { reply = true } = {}) {
      const r = this.raw(encodeRequest(name, values, { reply }));
      return r && decodeReply(r);
    },
  };
}

module.exports = { createHarness, PROGRAM };
