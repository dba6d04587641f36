'use strict';
// Several robot bodies in one continuous arena, whatever moves them: the simulator's lockstep
// program loops (arena-robots.js) or the emulated bricks' motors (nxt-bridge/emulator/shared-arena.js).
// The bodies get their names, colours and start poses here, each its own world of the arena seeded
// by its name (so nothing depends on the order they are listed in), sees the others as circles
// (world.setOthers: the ultrasonic sensor and the bumpers see them, the body cannot enter them),
// and two bodies that moved at once and would still meet are found here to be put back.
const { createWorld } = require('./world');

const MAX_ROBOTS = 8;
const ROBOT_COLOURS = ['red', 'blue', 'green', 'orange', 'violet', 'cyan', 'magenta', 'brown'];

function robotError(message) {
  const err = new Error(message);
  err.userFacing = true;
  return err;
}

/** A 32-bit hash of a name (FNV-1a), so each robot's noise stream follows its name, not its place. */
function nameHash(name) {
  let h = 0x811c9dc5;
  for (let i = 0; i < name.length; i += 1) h = Math.imul(h ^ name.charCodeAt(i), 0x01000193);
  return h >>> 0;
}

/**
 * The robots as given ({name?, colour?, start?, ...}), with names, colours and start poses filled in
 * (the arena's starts in turn) and checked: 1 to MAX_ROBOTS, distinct names, not inside each other.
 */
function placeRobots(arena, profile, robots) {
  if (!Array.isArray(robots) || robots.length < 1 || robots.length > MAX_ROBOTS) {
    throw robotError(`an arena holds 1 to ${MAX_ROBOTS} robots, got ${Array.isArray(robots) ? robots.length : 'none'}`);
  }
  if (arena.kind !== 'continuous') throw robotError(`several robots run in continuous arenas only; '${arena.name}' is a grid arena`);
  const list = robots.map((r, i) => ({
    ...r,
    name: r.name || `robot ${i + 1}`,
    colour: r.colour || ROBOT_COLOURS[i % ROBOT_COLOURS.length],
    start: r.start || arena.start[i % arena.start.length],
  }));
  const names = new Set();
  for (const r of list) {
    if (names.has(r.name)) throw robotError(`two robots are named '${r.name}': each needs its own name`);
    names.add(r.name);
  }
  const reach = 2 * profile.bodyRadiusCm;
  for (let i = 0; i < list.length; i += 1) {
    for (let j = i + 1; j < list.length; j += 1) {
      const a = list[i].start;
      const b = list[j].start;
      if (Math.hypot(a.x - b.x, a.y - b.y) < reach) {
        throw robotError(`robots '${list[i].name}' and '${list[j].name}' would start inside each other at (${a.x}, ${a.y}) and (${b.x}, ${b.y}): give them start poses at least ${reach} cm apart`);
      }
    }
  }
  return list;
}

/** A robot's own random seed: the run's seed salted by its name. */
function robotSeed(seed, name) {
  return (seed ^ nameHash(name)) >>> 0;
}

/** A placed robot's own world of the arena, standing at its start, its noise seeded by its name. */
function worldOf(arena, profile, robot, seed) {
  const world = createWorld(arena, profile, { seed: robotSeed(seed, robot.name) });
  world.pose = robot.start;
  return world;
}

/**
 * Keeps every world's view of the other bodies up to date: the returned place() hands each world
 * the others' circles where they stand now (call it after bodies moved). No allocation per call.
 */
function createOthersPlacer(worlds, radius) {
  const n = worlds.length;
  const circles = new Float64Array(3 * n);
  const others = worlds.map(() => new Float64Array(3 * (n - 1)));
  return function place() {
    worlds.forEach((w, i) => {
      const p = w.pose;
      circles[3 * i] = p.x;
      circles[3 * i + 1] = p.y;
      circles[3 * i + 2] = radius;
    });
    worlds.forEach((w, i) => {
      const mine = others[i];
      let k = 0;
      for (let j = 0; j < n; j += 1) {
        if (j === i) continue;
        mine[k++] = circles[3 * j];
        mine[k++] = circles[3 * j + 1];
        mine[k++] = circles[3 * j + 2];
      }
      w.setOthers(mine, n - 1);
    });
  };
}

/**
 * Of bodies that moved at once ({before, after} poses; each swept against the others where they
 * stood), those that would still come closer than `reach` on the way: each of them is put back.
 */
function meetingMoves(movers, reach) {
  const meet = new Set();
  for (let a = 0; a < movers.length; a += 1) {
    for (let b = a + 1; b < movers.length; b += 1) {
      if (pathsMeet(movers[a], movers[b], reach)) {
        meet.add(movers[a]);
        meet.add(movers[b]);
      }
    }
  }
  return meet;
}

/** Whether two bodies moving at once from `before` to `after` come closer than `reach` on the way. */
function pathsMeet(a, b, reach) {
  const px = b.before.x - a.before.x;
  const py = b.before.y - a.before.y;
  const vx = (b.after.x - b.before.x) - (a.after.x - a.before.x);
  const vy = (b.after.y - b.before.y) - (a.after.y - a.before.y);
  const v2 = vx * vx + vy * vy;
  const t = v2 === 0 ? 0 : Math.max(0, Math.min(1, -(px * vx + py * vy) / v2));
  return Math.hypot(px + t * vx, py + t * vy) < reach;
}

module.exports = { MAX_ROBOTS, ROBOT_COLOURS, robotError, placeRobots, robotSeed, worldOf, createOthersPlacer, meetingMoves };
