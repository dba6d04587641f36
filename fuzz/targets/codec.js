'use strict';
// The NXT protocol codec: random and mutated telegrams decoded as requests and replies, and
// byte streams deframed; a bad telegram is a CodecError, never another exception.
const { decodeRequest, decodeReply, encodeRequest, CodecError } = require('../../nxt-bridge/codec');
const { createDeframer } = require('../../nxt-bridge/framing');
const { randomBytes } = require('../mutate');

const VALID = [encodeRequest('getBatteryLevel'), encodeRequest('keepAlive'), encodeRequest('getDeviceInfo'), encodeRequest('getOutputState', { port: 1 })];

module.exports = {
  name: 'codec',
  ciCount: 3000, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'nxt-bridge/codec decodeRequest, decodeReply and the deframer on random telegrams',
  generate: (random) => {
    if (random.chance(0.5)) return randomBytes(random, random.int(70));
    const bytes = Uint8Array.from(random.pick(VALID));
    for (let k = random.int(4); k >= 0; k--) bytes[random.int(bytes.length)] = random.int(256);
    return random.chance(0.3) ? bytes.slice(0, random.int(bytes.length + 1)) : bytes;
  },
  run(bytes) {
    let accepted = false;
    for (const decode of [decodeRequest, (t) => decodeReply(t), (t) => decodeReply(t, { system: true })]) {
      try {
        decode(bytes);
        accepted = true;
      } catch (err) {
        if (!(err instanceof CodecError)) throw err;
      }
    }
    createDeframer().push(bytes);
    return accepted ? 'accepted' : 'rejected';
  },
};
