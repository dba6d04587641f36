'use strict';
// Two NXTs at once (the robot panel's second robot): two robot services, each its own link and
// its own twin; emulated in the host, both twins drive in one arena (emulated-arena.js). Calls name the link ({link: 2}, handlers.js); the second link's events carry
// `link: 2`, so the panel's first robot never takes them for its own. The shells attach and close
// both as one.
const { createRobotService } = require('./robot-service');
const { createEmulatedArenas } = require('./emulated-arena');

function createRobotLinks(deps = {}) {
  // Both links' "try without a robot" bricks drive in one arena in the host, seeing each other.
  const emulatedArenas = createEmulatedArenas();
  const first = createRobotService({ ...deps, emulatedArenas, emulatedName: 'Emulated NXT' });
  const second = createRobotService({ ...deps, emulatedArenas, emulatedName: 'Emulated NXT 2' });
  return {
    first,
    second,
    /** Adds a client's event sink to both links; returns detach (the last detach releases both robots). */
    attach(send) {
      const detachFirst = first.attach(send);
      const detachSecond = second.attach((event, data) => send(event, { ...data, link: 2 }));
      return () => {
        detachFirst();
        detachSecond();
      };
    },
    close: () => Promise.all([first.close(), second.close()]),
  };
}

module.exports = { createRobotLinks };
