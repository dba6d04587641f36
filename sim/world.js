'use strict';
// createWorld(arena, profile, {seed}): the one robot-in-an-arena interface the episode runner,
// the evolver and the NXT emulator's digital twin drive. Continuous arenas are a matter-js world
// with analytic motion (continuous-world.js); grid arenas are cell worlds (grid-world.js).
// Both offer: pose {x, y, heading} (get/set), advance(cm) -> {moved, bumped}, rotate(deg),
// sense() -> {distanceCm, colour, colourAhead, bump, goalReached, foodAhead}, visits, reset({seed}).
// Continuous worlds add the twin's exact wheel motion: spinWheels, driveWheels, saveMotion and
// restoreMotion (docs/sim.md); moves and turns go by whole wheel degrees (drive-train.js).
const { createContinuousWorld } = require('./continuous-world');
const { createGridWorld } = require('./grid-world');
const { makeProfile } = require('./profile');

function createWorld(arena, profile = makeProfile(), options = {}) {
  return arena.kind === 'grid' ? createGridWorld(arena, profile, options) : createContinuousWorld(arena, profile, options);
}

module.exports = { createWorld };
