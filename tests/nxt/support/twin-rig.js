'use strict';
// An emulated NXT in a sim arena, in this process: link, robot, and the twin's world to check against.
const { createWorld } = require('../../../sim/world');
const { makeProfile } = require('../../../sim/profile');
const { getArena, validateArena } = require('../../../sim/arenas');
const { createTwin } = require('../../../nxt-bridge/emulator/twin');
const { createEmulatedTransport } = require('../../../nxt-bridge/transports/emulated');
const { createLink } = require('../../../nxt-bridge/link');
const { createNxtRobot } = require('../../../nxt-bridge/robot');

// A 200 × 100 cm box: white floor, a yellow half on the right, the goal in the middle of it.
const BOX = validateArena({
  format: 'evobot-arena', version: 1, name: 'box', kind: 'continuous', width: 200, height: 100, cellSize: 10,
  boundary: { colour: 'red' },
  regions: [{ shape: 'rect', x: 120, y: 0, w: 80, h: 100, colour: 'yellow' }],
  goal: { shape: 'rect', x: 150, y: 30, w: 40, h: 40, colour: 'yellow' },
  start: [{ x: 50, y: 50, heading: 0 }],
}, 'box.json');

/** @param {{world?: object}} [options] world: an existing world of `arena` to reuse (it is reset) */
async function createRig({ arena = BOX, speed = 50, firmware = {}, host = {}, robot: robotOptions = {}, replyTimeoutMs = 2000, world: reused } = {}) {
  const resolved = typeof arena === 'string' ? getArena(arena) : arena;
  const profile = reused ? reused.profile : makeProfile();
  const world = reused || createWorld(resolved, profile, { seed: 0 });
  world.reset({ seed: 0 });
  const twin = createTwin({ world, profile });
  const { transport, host: emulatorHost } = createEmulatedTransport({
    speed, ...host, firmwareOptions: { twin, devices: twin.devices, ...firmware },
  });
  const link = createLink(transport, { sendSpacingMs: 0, replyTimeoutMs });
  const robot = createNxtRobot(link, { profile, pollMs: 2, startPose: resolved.start[0], ...robotOptions });
  await robot.start();
  return { robot, link, world, transport, host: emulatorHost, profile, arena: resolved };
}

module.exports = { createRig, BOX };
