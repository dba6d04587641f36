'use strict';
// A transport whose far end the test plays by hand: it records writes and injects bytes.
function createFakeTransport() {
  const data = [];
  const closers = [];
  const writes = [];
  let onWrite = () => {};
  return {
    writes,
    transport: {
      write(bytes) { writes.push(Uint8Array.from(bytes)); onWrite(bytes); },
      onData: (fn) => data.push(fn),
      onClose: (fn) => closers.push(fn),
      close() { closers.forEach((fn) => fn('closed by test')); },
    },
    /** Calls fn(bytes) on every write (the far end answering). */
    answer(fn) { onWrite = fn; },
    inject(bytes) { data.forEach((fn) => fn(Uint8Array.from(bytes))); },
    sever(why) { closers.forEach((fn) => fn(why)); },
  };
}
module.exports = { createFakeTransport };
