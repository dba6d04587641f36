'use strict';
// An emulated NXT in a sim arena, in this process: link, robot, and the twin's world to check against.
const { createWorld } = require('../../../sim/world');
const { makeProfile } = require('../../../sim/profile');
const { getArena, validateArena } = require('../../../sim/arenas');
const { createTwin } = require('../../../nxt-bridge/emulator/twin');
const { createEmulatedTransport } = require('../../../nxt-bridge/transports/emulated');
const { createLink } = require('../../../nxt-bridge/link');
const { createNxtRobot } = require('../../../nxt-bridge/robot');
const { createVirtualClock } = require('../../../nxt-bridge/clock');
const { realismOptions } = require('../../../nxt-bridge/emulator/realism');

// A 200 × 100 cm box: white floor, a yellow half on the right, the goal in the middle of it.
const BOX = validateArena({
  format: 'evobot-arena', version: 1, name: 'box', kind: 'continuous', width: 200, height: 100, cellSize: 10,
  boundary: { colour: 'red' },
  regions: [{ shape: 'rect', x: 120, y: 0, w: 80, h: 100, colour: 'yellow' }],
  goal: { shape: 'rect', x: 150, y: 30, w: 40, h: 40, colour: 'yellow' },
  start: [{ x: 50, y: 50, heading: 0 }],
}, 'box.json');

/**
 * @param {{world?: object, realistic?: boolean, twin?: object, clock?: object}} [options] world: an existing
 *   world of `arena` to reuse (it is reset); realistic: the emulator's realistic defaults instead of the
 *   ideal twin; twin: createTwin options (stallAtWalls); clock: the brick and the robot run on it
 *   (default: a fresh virtual clock, so nothing waits)
 */
async function createRig({ arena = BOX, speed = 50, firmware = {}, host = {}, robot: robotOptions = {}, replyTimeoutMs = 2000, world: reused,
  realistic = false, twin: twinOptions = {}, clock = createVirtualClock() } = {}) {
  const resolved = typeof arena === 'string' ? getArena(arena) : arena;
  const profile = reused ? reused.profile : makeProfile();
  const world = reused || createWorld(resolved, profile, { seed: 0 });
  world.reset({ seed: 0 });
  const twin = createTwin({ world, profile, ...twinOptions });
  const realism = realismOptions(!realistic);
  const { transport, host: emulatorHost } = createEmulatedTransport({
    speed, clock, ...realism.host, ...host, firmwareOptions: { twin, devices: twin.devices, ...realism.firmware, ...firmware },
  });
  const link = createLink(transport, { sendSpacingMs: 0, replyTimeoutMs, clock });
  const robot = createNxtRobot(link, { profile, pollMs: 2, startPose: resolved.start[0], ...robotOptions });
  await robot.start();
  return { robot, link, world, transport, host: emulatorHost, profile, arena: resolved, clock };
}

module.exports = { createRig, BOX };
