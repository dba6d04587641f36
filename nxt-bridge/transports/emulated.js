'use strict';
// Emulated NXTs in the same process, as transports. Pure (browser and Node): a brick runs on the
// wall clock via host.start(), or on a virtual clock (clock.js) that the client's link shares, so
// tests never wait. createEmulatedTransport: one brick in a world of its own (the tests' fast
// path, tests/nxt/support/twin-rig.js); createEmulatedArena: bricks in one arena
// (emulator/shared-arena.js), in lockstep, each behind its own transport (the robot panel's
// "try without a robot" bricks of both links, app/host/emulated-arena.js).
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
 * One arena that emulated bricks join and leave while it runs, each behind its own transport (one
 * link each): the app's "try without a robot" bricks of both links, the tests' several bricks.
 * @param {{arena, profile?, seed?, noise?, stallAtWalls?, clock?, firmwareOptions?}} options and
 *   createEmulatorHost options for every brick (latencyMs, jitterMs, turnaroundMs, speed); the arena
 *   runs on `clock` when it is virtual, else on the wall clock at `speed`
 * @returns {{join: function({name, start?}): {name, colour, start, world, transport, host}, size: number, close: function()}}
 *   join: each brick's firmware answers to its name; its transport's close takes it out of the arena
 */
function createEmulatedArena({ arena, profile, seed = 0, noise, stallAtWalls, clock, firmwareOptions = {}, ...hostOptions }) {
  const shared = createSharedArena({ arena, profile, seed, noise, stallAtWalls });
  const virtual = Boolean(clock && clock.virtual);
  let detach = null; // the arena's clock runs while a brick is in it
  const run = () => {
    if (virtual) detach = shared.runOn(clock);
    else shared.start({ speed: hostOptions.speed, intervalMs: 1 });
  };
  function close() {
    if (detach) detach();
    detach = null;
    shared.stop();
  }
  return {
    join(brick) {
      const member = shared.join(brick);
      const made = hostWithTransport({
        ...hostOptions, firmwareOptions: { ...firmwareOptions, ...member.firmware },
      });
      member.attach(made.host);
      if (shared.size === 1) run();
      made.drivenBy(virtual ? clock.poke : () => {}, () => {
        member.leave();
        if (shared.size === 0) close();
      });
      return { name: member.name, colour: member.colour, start: member.start, world: member.world, transport: made.transport, host: made.host };
    },
    get size() { return shared.size; },
    /** Stops the arena's clock (its bricks answer no more). */
    close,
  };
}

/**
 * Several emulated bricks in one arena from the start, each behind its own transport.
 * @param {object} options createEmulatedArena's, and `bricks`: Array<{name, start?}>
 * @returns {{bricks: Array<{name, colour, start, world, transport, host}>, close: function()}}
 */
function createEmulatedBricks({ bricks, ...options }) {
  const shared = createEmulatedArena(options);
  try {
    return { bricks: bricks.map((b) => shared.join(b)), close: shared.close };
  } catch (err) {
    shared.close();
    throw err;
  }
}

module.exports = { createEmulatedTransport, createEmulatedArena, createEmulatedBricks };
