'use strict';
// Several emulated bricks in ONE arena, as several real robots in one room: each brick's twin
// (twin.js) drives its own body, and the bodies are the simulator's several robots in one arena
// (sim/arena-bodies.js): each sees the others with its ultrasonic sensor and bumpers and cannot
// enter them. The bricks run in lockstep, one brick ms at a time: every brick ticks (its motors
// turn, its sensors read the bodies as the last ms left them), then the arena settles the ms at
// once: a body that moved is swept against the others where they stood, and two that moved at
// once and would still meet go only as far together as they can, bumper to bumper, their wheels
// slipping (or stalling) the rest (bumpers pressed when driving forwards). Nothing depends on the order the bricks are listed in: every brick sees the same
// snapshot, and each one's noise is seeded by its name. Bricks may join and leave while it runs
// (the app's two links connect one after the other).
const { makeProfile } = require('../../sim/profile');
const { placeRobots, robotSeed, worldOf, createOthersPlacer, meetingMoves } = require('../../sim/arena-bodies');
const { createTwin } = require('./twin');
const { brickAddress } = require('./firmware');
const { driveOnWallClock } = require('./wall-clock');

const OVERLAP_CM = 1e-6; // bodies closer than their radii by more than this overlap (as the simulator's)
const CLOSE_IN_HALVINGS = 10; // bodies that meet end within a thousandth of a ms's move of touching

/**
 * @param {{arena: object, profile?: object, seed?: number, noise?: {distanceCm?: number, colourRgb?: number},
 *   stallAtWalls?: boolean}} options
 * @returns {{join: function({name, start?, colour?}): object, size: number, device, runOn, start, stop}}
 *   join: a brick enters the arena (1 to 8 at once; names distinct; its start defaults to the arena's
 *   next start pose, and must be clear of the bodies there); give its firmware the `firmware` options
 *   (its name, its own Bluetooth address, the twin and its devices), then attach(host) its host (host.js); leave()
 *   takes it out again. The arena's clock (runOn a virtual clock, or start on the wall clock) ticks
 *   every attached host in lockstep.
 */
function createSharedArena({ arena, profile = makeProfile(), seed = 0, noise = {}, stallAtWalls = false }) {
  const members = [];
  let placeOthers = () => {};
  let driver = null;
  let joined = 0; // each brick gets its own Bluetooth address, as two real bricks
  const reach = 2 * profile.bodyRadiusCm - OVERLAP_CM;

  function regroup() {
    placeOthers = createOthersPlacer(members.map((m) => m.world), profile.bodyRadiusCm);
    placeOthers();
  }

  function join(brick) {
    const here = members.map((m) => ({ name: m.name, colour: m.colour, start: m.world.pose }));
    const placed = placeRobots(arena, profile, [...here, brick])[here.length];
    const world = worldOf(arena, profile, placed, seed);
    const twin = createTwin({ world, profile, noise, seed: robotSeed(seed, placed.name), stallAtWalls });
    const m = { name: placed.name, colour: placed.colour, start: placed.start, world, twin, host: null, saved: world.saveMotion(), at: world.pose };
    members.push(m);
    regroup();
    return {
      name: m.name, colour: m.colour, start: m.start, world, twin,
      firmware: { name: m.name, address: brickAddress(joined++), twin, devices: twin.devices },
      attach(host) {
        m.host = host;
        if (driver) host.drivenBy(driver);
      },
      leave() {
        const i = members.indexOf(m);
        if (i < 0) return;
        members.splice(i, 1);
        regroup();
      },
    };
  }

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

  // Every attached brick, one ms at a time, then the arena settles the ms.
  const hosts = () => members.filter((m) => m.host).map((m) => m.host);
  const device = {
    tick() {
      let sent = false;
      for (const m of members) if (m.host) sent = m.host.device.tick() || sent;
      settle();
      return sent;
    },
    quietFor: () => Math.min(Infinity, ...hosts().map((h) => h.device.quietFor())),
    skip: (ms) => hosts().forEach((h) => h.device.skip(ms)),
    flush: () => hosts().forEach((h) => h.device.flush()),
  };

  return {
    join,
    get size() { return members.length; },
    device,
    /** Runs the arena on a virtual clock (clock.js); returns detach. */
    runOn: (clock) => clock.attach(device),
    /** Runs the arena on the wall clock, `speed` brick ms per wall ms (input to any brick wakes it). */
    start({ speed = 1, intervalMs = 2 } = {}) {
      driver = driveOnWallClock(device, { speed, intervalMs });
      hosts().forEach((h) => h.drivenBy(driver));
    },
    stop() {
      if (driver) driver.stop();
      driver = null;
    },
  };
}

module.exports = { createSharedArena };
