'use strict';
// Dead reckoning from the wheels' RotationCount (§7.4): the pose the robot panel shows for a
// tethered robot. Units as the arena's: cm, y down, heading in degrees with 90 = up the screen.
const { createDriveTrain } = require('../sim/drive-train');

function createOdometry(profile, start = { x: 0, y: 0, heading: 0 }) {
  const cmPerDeg = createDriveTrain(profile).cmOfWheelDeg(1); // the wheel geometry the simulator uses
  const trackCm = profile.trackWidthMm / 10;
  let pose = { ...start };
  let last = null;

  return {
    /** Feeds the current counters; returns the new pose. */
    update(leftCount, rightCount) {
      if (last) {
        const dL = (leftCount - last[0]) * cmPerDeg;
        const dR = (rightCount - last[1]) * cmPerDeg;
        const ds = (dL + dR) / 2;
        const dTheta = (dR - dL) / trackCm; // radians, counter-clockwise = left
        const mid = (pose.heading * Math.PI) / 180 + dTheta / 2;
        pose = {
          x: pose.x + ds * Math.cos(mid),
          y: pose.y - ds * Math.sin(mid), // y grows downwards
          heading: (((pose.heading + (dTheta * 180) / Math.PI) % 360) + 360) % 360,
        };
      }
      last = [leftCount, rightCount];
      return { ...pose };
    },
    get pose() { return { ...pose }; },
    reset(newStart = { x: 0, y: 0, heading: 0 }) {
      pose = { ...newStart };
      last = null;
    },
  };
}

module.exports = { createOdometry };
