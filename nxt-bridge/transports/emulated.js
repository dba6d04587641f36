'use strict';
// An emulated NXT in the same process, as a transport: the robot panel's "no hardware" mode and
// the tests' fast path. Pure (browser and Node): the brick runs on the wall clock via host.start(),
// or on a virtual clock (clock.js) that the client's link shares, so tests never wait.
const { createEmulatorHost } = require('../emulator/host');
const { createFirmware } = require('../emulator/firmware');

/**
 * @param {object} [hostOptions] createEmulatorHost options (firmwareOptions, latencyMs, jitterMs, turnaroundMs,
 *   speed) and `clock`: a virtual clock to run the brick on (give the link the same clock)
 * @returns {{transport, host}} hand `transport` to createLink
 */
function createEmulatedTransport({ clock, ...hostOptions } = {}) {
  const dataListeners = [];
  const closeListeners = [];
  let open = true;
  const host = createEmulatorHost({
    createFirmware,
    ...hostOptions,
    write: (bytes) => { if (open) dataListeners.forEach((fn) => fn(bytes)); },
  });
  const detach = clock && clock.virtual ? host.runOn(clock) : (host.start({ intervalMs: 1 }), null);
  const transport = {
    write(bytes) {
      if (!open) return;
      host.input(bytes);
      if (detach) clock.poke();
    },
    onData: (fn) => dataListeners.push(fn),
    onClose: (fn) => closeListeners.push(fn),
    close() {
      if (!open) return;
      open = false;
      if (detach) detach();
      else host.stop();
      closeListeners.forEach((fn) => fn('closed'));
    },
  };
  return { transport, host };
}

module.exports = { createEmulatedTransport };
