'use strict';
// The host's "try without a robot" bricks (robot-service.js): every link's emulated NXT joins one
// arena in the host, so the two links' bricks see and block each other as two robots in one room
// (nxt-bridge/emulator/shared-arena.js). The arena is the one the first brick was connected with;
// a brick connected with another arena or profile (the project changed meanwhile) starts a new one,
// and the old one goes on for the bricks still in it. Ideal twins (no Bluetooth delays, exact
// motors), so a program played here ends as in the simulator.
const { createEmulatedArena } = require('../../nxt-bridge/transports/emulated');

function createEmulatedArenas() {
  let current = null; // {key, arena}
  return {
    /**
     * @param {{arena: object, profile: object, seed: number, speed: number, name: string, start: object}} brick
     * @returns {{transport, world, start}} the brick, standing at `start`; its transport's close takes it out
     */
    join({ arena, profile, seed, speed, name, start }) {
      const key = JSON.stringify([arena, profile, seed]);
      if (!current || current.key !== key || current.arena.size === 0) {
        // The arena runs at the speed of the brick that opened it; one left empty has stopped.
        current = { key, arena: createEmulatedArena({ arena, profile, seed, speed, firmwareOptions: { idealMotors: true } }) };
      }
      return current.arena.join({ name, start });
    },
  };
}

module.exports = { createEmulatedArenas };
