'use strict';
// An emulated NXT in the same process, as a transport: the robot panel's "no hardware" mode and
// the tests' fast path. Pure (browser and Node): the brick runs on the wall clock via host.start(),
// or on a virtual clock (clock.js) that the client's link shares, so tests never wait. Several
// bricks in one arena (emulator/shared-arena.js) run in lockstep, each behind its own transport.
const { createEmulatorHost } = require('../emulator/host');
const { createFirmware } = require('../emulator/firmware');
const { createSharedArena } = require('../emulator/shared-arena');

/** A host for one brick and the transport a link reads and writes it through. */
function hostWithTransport(hostOptions) {
  const dataListeners = [];
  const closeListeners = [];
  let open = true;
  let wake = () => {};
  let release = () => {};
  const host = createEmulatorHost({
    createFirmware,
    ...hostOptions,
    write: (bytes) => { if (open) dataListeners.forEach((fn) => fn(bytes)); },
  });
  const transport = {
    write(bytes) {
      if (!open) return;
      host.input(bytes);
      wake();
    },
    onData: (fn) => dataListeners.push(fn),
    onClose: (fn) => closeListeners.push(fn),
    close() {
      if (!open) return;
      open = false;
      release();
      closeListeners.forEach((fn) => fn('closed'));
    },
  };
  // How the brick's clock is woken by input and let go when the transport closes.
  const drivenBy = (onInput, onClose) => {
    wake = onInput;
    release = onClose;
  };
  return { host, transport, drivenBy };
}

/**
 * @param {object} [hostOptions] createEmulatorHost options (firmwareOptions, latencyMs, jitterMs, turnaroundMs,
 *   speed) and `clock`: a virtual clock to run the brick on (give the link the same clock)
 * @returns {{transport, host}} hand `transport` to createLink
 */
function createEmulatedTransport({ clock, ...hostOptions } = {}) {
  const { host, transport, drivenBy } = hostWithTransport(hostOptions);
  if (clock && clock.virtual) {
    const detach = host.runOn(clock);
    drivenBy(clock.poke, detach);
  } else {
    host.start({ intervalMs: 1 });
    drivenBy(() => {}, host.stop);
  }
  return { transport, host };
}

/**
 * Several emulated bricks in one arena, each behind its own transport (one link each).
 * @param {{arena, profile?, bricks: Array<{name, start?}>, seed?, noise?, clock?, firmwareOptions?}} options
 *   and createEmulatorHost options for every brick (latencyMs, jitterMs, turnaroundMs, speed);
 *   each brick's firmware answers to its name
 * @returns {{bricks: Array<{name, colour, start, world, transport, host}>, close: function()}}
 *   close: stops the arena's clock (the transports stay usable until their own close)
 */
function createEmulatedBricks({ arena, profile, bricks, seed = 0, noise, stallAtWalls, clock, firmwareOptions = {}, ...hostOptions }) {
  const shared = createSharedArena({ arena, profile, bricks, seed, noise, stallAtWalls });
  const made = shared.bricks.map((b) => ({
    ...b,
    ...hostWithTransport({ ...hostOptions, firmwareOptions: { ...firmwareOptions, name: b.name, twin: b.twin, devices: b.twin.devices } }),
  }));
  const lockstep = shared.drive(made.map((b) => b.host));
  let close;
  if (clock && clock.virtual) {
    close = lockstep.runOn(clock);
    made.forEach((b) => b.drivenBy(clock.poke, () => {}));
  } else {
    lockstep.start({ speed: hostOptions.speed, intervalMs: 1 });
    made.forEach((b) => b.drivenBy(() => {}, () => {}));
    close = lockstep.stop;
  }
  return { bricks: made.map(({ name, colour, start, world, transport, host }) => ({ name, colour, start, world, transport, host })), close };
}

module.exports = { createEmulatedTransport, createEmulatedBricks };
