'use strict';
// "Same outcome as evobot run" (docs/nxt.md): the counters a tethered run must share with the
// simulator's run of the same program, arena, seed and max steps.

const OUTCOME_FIELDS = [
  { key: 'goalReached', word: 'rbGoal', read: (o) => o.goalReached },
  { key: 'steps', word: 'rbSteps', read: (o) => o.steps },
  { key: 'moves', word: 'rbMoves', read: (o) => o.moves },
  { key: 'turns', word: 'rbTurns', read: (o) => o.turns },
  { key: 'obstaclesDetected', word: 'rbObstacles', read: (o) => o.obstaclesDetected },
  { key: 'bumps', word: 'rbBumps', read: (o) => o.bumps },
  { key: 'fitness', word: 'rbFitness', read: (o) => o.fitness.maze },
];

/**
 * @param {object} robot the outcome of robot.play
 * @param {object|null} sim the simulator's result (null while it is not known)
 * @returns {{key, word, robot, sim, same}[]}
 */
function compareOutcomes(robot, sim) {
  return OUTCOME_FIELDS.map(({ key, word, read }) => {
    const r = read(robot);
    const s = sim ? read(sim) : null;
    return { key, word, robot: r, sim: s, same: sim ? r === s : null };
  });
}

module.exports = { compareOutcomes, OUTCOME_FIELDS };
