'use strict';
// The NXT emulator's telegram handling (its firmware's execute, the public request entry):
// sequences of random and mutated telegrams on one brick. Every telegram it cannot answer must
// get an error status, never an exception, and every reply must fit a frame.
const { createFirmware } = require('../../nxt-bridge/emulator/firmware');
const { encodeRequest } = require('../../nxt-bridge/codec');
const { frame } = require('../../nxt-bridge/framing');
const { randomBytes } = require('../mutate');

const VALID = [
  () => encodeRequest('getBatteryLevel'), () => encodeRequest('getDeviceInfo'), () => encodeRequest('keepAlive'),
  () => encodeRequest('getOutputState', { port: 1 }), () => encodeRequest('getInputValues', { port: 2 }),
];

function telegram(random) {
  const r = random.int(4);
  if (r === 0) return randomBytes(random, 2 + random.int(64));
  const bytes = Uint8Array.from(random.pick(VALID)());
  if (r === 1) return bytes;
  // A valid header with a random opcode and body: reaches every command handler with odd fields.
  const out = randomBytes(random, 2 + random.int(64));
  out[0] = random.pick([0x00, 0x01, 0x80, 0x81]);
  if (r === 2) out.set(bytes.slice(0, Math.min(bytes.length, out.length)));
  return out;
}

module.exports = {
  name: 'emulator',
  ciCount: 1000, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'nxt-bridge/emulator firmware execute() on sequences of 1-6 telegrams',
  generate: (random) => Array.from({ length: 1 + random.int(6) }, () => telegram(random)),
  run(telegrams) {
    const brick = createFirmware({ name: 'Fuzz', sleepTimeoutMs: 0 });
    for (const t of telegrams) {
      const reply = brick.execute(t);
      if (reply) frame(reply); // throws when a reply does not fit a frame
    }
    return 'accepted';
  },
};
