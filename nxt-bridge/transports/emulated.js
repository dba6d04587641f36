'use strict';
// An emulated NXT in the same process, as a transport: the robot panel's "no hardware" mode and
// the tests' fast path. Pure (browser and Node): the brick runs on the wall clock via host.start().
const { createEmulatorHost } = require('../emulator/host');
const { createFirmware } = require('../emulator/firmware');

/**
 * @param {object} [hostOptions] createEmulatorHost options (firmwareOptions, latencyMs, jitterMs, speed)
 * @returns {{transport, host}} hand `transport` to createLink
 */
function createEmulatedTransport(hostOptions = {}) {
  const dataListeners = [];
  const closeListeners = [];
  let open = true;
  const host = createEmulatorHost({
    createFirmware,
    ...hostOptions,
    write: (bytes) => { if (open) dataListeners.forEach((fn) => fn(bytes)); },
  });
  host.start({ intervalMs: 1 });
  const transport = {
    write(bytes) {
      if (open) host.input(bytes);
    },
    onData: (fn) => dataListeners.push(fn),
    onClose: (fn) => closeListeners.push(fn),
    close() {
      if (!open) return;
      open = false;
      host.stop();
      closeListeners.forEach((fn) => fn('closed'));
    },
  };
  return { transport, host };
}

module.exports = { createEmulatedTransport };
