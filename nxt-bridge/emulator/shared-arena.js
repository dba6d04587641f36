'use strict';
// Several emulated bricks in ONE arena, as several real robots in one room: each brick's twin
// (twin.js) drives its own body, and the bodies are the simulator's several robots in one arena
// (sim/arena-bodies.js): each sees the others with its ultrasonic sensor and bumpers and cannot
// enter them. The bricks run in lockstep, one brick ms at a time: every brick ticks (its motors
// turn, its sensors read the bodies as the last ms left them), then the arena settles the ms at
// once: a body that moved is swept against the others where they stood, and two that moved at
// once and would still meet are both put back, their wheels slipping (bumpers pressed when driving
// forwards). Nothing depends on the order the bricks are listed in: every brick sees the same
// snapshot, and each one's noise is seeded by its name.
const { makeProfile } = require('../../sim/profile');
const { placeRobots, robotSeed, worldOf, createOthersPlacer, meetingMoves } = require('../../sim/arena-bodies');
const { createTwin } = require('./twin');
const { driveOnWallClock } = require('./wall-clock');

const OVERLAP_CM = 1e-6; // bodies closer than their radii by more than this overlap (as the simulator's)
const CLOSE_IN_HALVINGS = 10; // bodies that meet end within a thousandth of a ms's move of touching

/**
 * @param {{arena: object, profile?: object, bricks: Array<{name: string, start?: object, colour?: string}>,
 *   seed?: number, noise?: {distanceCm?: number, colourRgb?: number}, stallAtWalls?: boolean}} options
 *   bricks: 1 to 8 (names distinct; starts default to the arena's start poses in turn)
 * @returns {{bricks: Array<{name, colour, start, world, twin}>, drive: function(object[]): object}}
 *   give each brick's firmware its `twin` (createFirmware({twin, devices: twin.devices})), then
 *   drive(hosts): the hosts of the bricks' firmwares, in the same order, run in lockstep
 */
function createSharedArena({ arena, profile = makeProfile(), bricks, seed = 0, noise = {}, stallAtWalls = false }) {
  const members = placeRobots(arena, profile, bricks).map((b) => {
    const world = worldOf(arena, profile, b, seed);
    const twin = createTwin({ world, profile, noise, seed: robotSeed(seed, b.name), stallAtWalls });
    return { name: b.name, colour: b.colour, start: b.start, world, twin, saved: world.saveMotion(), at: world.pose };
  });
  const placeOthers = createOthersPlacer(members.map((m) => m.world), profile.bodyRadiusCm);
  placeOthers();
  const reach = 2 * profile.bodyRadiusCm - OVERLAP_CM;

  // The end of one brick ms, once every brick ticked.
  function settle() {
    const movers = [];
    for (const m of members) {
      m.twin.flush();
      const after = m.world.pose;
      if (after.x !== m.at.x || after.y !== m.at.y) movers.push({ m, before: m.at, after });
    }
    if (movers.length > 0) {
      const held = meetingMoves(movers, reach);
      if (held.size > 0) closeIn(movers, held);
      const moved = movers.filter((mover) => !held.has(mover) || mover.after.x !== mover.before.x || mover.after.y !== mover.before.y);
      if (moved.length > 0) {
        placeOthers();
        // A segment replays from its start against the others where they stand: it starts afresh
        // for every body that saw another one move.
        for (const m of members) if (moved.some((mover) => mover.m !== m)) m.twin.restart();
      }
    }
    for (const m of members) {
      m.saved = m.world.saveMotion();
      m.at = m.world.pose;
    }
  }

  /**
   * Bodies whose moves would meet go only as far together as they can without meeting (the same
   * share of each one's move, found by halving), so they end bumper to bumper.
   */
  function closeIn(movers, held) {
    const list = [...held];
    const lengths = list.map((mover) => Math.hypot(mover.after.x - mover.before.x, mover.after.y - mover.before.y));
    const trial = movers.map((mover) => ({ before: mover.before, after: mover.after }));
    const at = (mover, share) => ({
      x: mover.before.x + share * (mover.after.x - mover.before.x), y: mover.before.y + share * (mover.after.y - mover.before.y),
    });
    let free = 0;
    let meets = 1;
    for (let i = 0; i < CLOSE_IN_HALVINGS; i += 1) {
      const share = (free + meets) / 2;
      list.forEach((mover) => { trial[movers.indexOf(mover)].after = at(mover, share); });
      if (meetingMoves(trial, reach).size === 0) free = share;
      else meets = share;
    }
    list.forEach((mover, k) => {
      mover.m.twin.hold(mover.m.saved, free * lengths[k]);
      mover.after = mover.m.world.pose;
    });
  }

  /** The bricks' hosts (host.js), in the bricks' order, as one device a clock drives. */
  function drive(hosts) {
    if (hosts.length !== members.length) throw new Error(`the arena has ${members.length} bricks, got ${hosts.length} hosts`);
    const device = {
      tick() {
        let sent = false;
        for (const h of hosts) sent = h.device.tick() || sent;
        settle();
        return sent;
      },
      quietFor: () => Math.min(...hosts.map((h) => h.device.quietFor())),
      skip: (ms) => hosts.forEach((h) => h.device.skip(ms)),
      flush: () => hosts.forEach((h) => h.device.flush()),
    };
    let driver = null;
    return {
      device,
      /** On a virtual clock (clock.js); returns detach. */
      runOn: (clock) => clock.attach(device),
      /** On the wall clock, `speed` brick ms per wall ms. */
      start({ speed = 1, intervalMs = 2 } = {}) {
        driver = driveOnWallClock(device, { speed, intervalMs });
        hosts.forEach((h) => h.drivenBy(driver));
      },
      stop() {
        if (driver) driver.stop();
        driver = null;
      },
    };
  }

  return { bricks: members.map(({ name, colour, start, world, twin }) => ({ name, colour, start, world, twin })), drive };
}

module.exports = { createSharedArena };
