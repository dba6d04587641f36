'use strict';
// Drives emulated bricks from the wall clock (that is the device, not the simulator), optionally
// faster (`speed` brick ms per wall ms): a timer runs the brick ms the wall clock owes, and bytes
// just arrived (wake) run up to MAX_LEAD_MS ahead, so an answer (and a short I²C transaction) need
// not wait for the next timer; the timer then waits until the wall clock caught up. The device is
// one brick (host.js) or the bricks of one arena in lockstep (shared-arena.js).
const MAX_LEAD_MS = 5;
const MOST_OWED_MS = 1000; // a stalled host skips, rather than running a backlog

/**
 * @param {{tick: function(): boolean, flush: function()}} device one brick ms per tick
 * @param {{speed?: number, intervalMs?: number}} [options]
 * @returns {{wake: function(), stop: function()}}
 */
function driveOnWallClock(device, { speed = 1, intervalMs = 2 } = {}) {
  let lastWall = Date.now();
  let owed = 0; // brick ms the wall clock is owed (negative: the brick ran ahead)
  let running = true;

  function pump(eager) {
    const wall = Date.now();
    owed = Math.min(owed + (wall - lastWall) * speed, MOST_OWED_MS);
    lastWall = wall;
    const ticks = Math.floor(owed);
    if (ticks > 0) {
      owed -= ticks;
      for (let i = 0; i < ticks; i++) device.tick();
    }
    while (eager && owed > -MAX_LEAD_MS) {
      owed -= 1;
      device.tick();
    }
    device.flush();
  }

  const timer = setInterval(() => pump(false), intervalMs);
  return {
    wake: () => queueMicrotask(() => { if (running) pump(true); }),
    stop() {
      running = false;
      clearInterval(timer);
    },
  };
}

module.exports = { driveOnWallClock };
