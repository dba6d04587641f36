'use strict';
// What the Table 3.1 reporters `heading` (angle-data) and `tacho` (tacho-data) read, one rule
// for the simulator (sim/episode.js) and the tethered robot (nxt-bridge/robot.js), so a program
// that branches on them takes the same branch in both. Pure (no DOM, no Node built-ins).
const { roundSymmetric } = require('./drive-train');

/**
 * The turn since the program started, in whole degrees 0..359, counter-clockwise (left) positive:
 * the start of a run is 0 whatever way the robot faces, which a tethered robot can know without
 * an arena (its odometry starts where it stands).
 */
function headingSinceStart(startDeg, nowDeg) {
  const turned = (((nowDeg - startDeg) % 360) + 360) % 360;
  const whole = Math.round(turned);
  return whole === 360 ? 0 : whole;
}

/**
 * The two wheels' mean rotation in whole degrees: a spin on the spot turns them by opposite
 * amounts and counts nothing, so this is the distance driven (backwards counts down).
 */
function meanWheelDeg(leftDeg, rightDeg) {
  return roundSymmetric((leftDeg + rightDeg) / 2);
}

module.exports = { headingSinceStart, meanWheelDeg };
