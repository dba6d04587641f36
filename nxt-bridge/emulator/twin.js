'use strict';
// The digital twin: the emulated brick's motors drive a robot in a sim arena and its sensors read
// that arena. Every firmware ms the wheel angles of the profile's left/right motors become a
// differential-drive motion (§7.4) applied to a sim world (createWorld's advance/rotate), and
// the sensors read world.sense(). A wheel against a wall slips: the robot stays, the tacho counts.
//
// The twin's sensors mirror the simulator's robot so a tethered run can match `evobot run`:
// the colour sensor reads the spot one step ahead (the simulator's `colour-ahead?` patch), and
// input S2 carries an emulator-only "goal marker" switch, pressed while the body centre is in the
// goal region (a real robot detects its goal with the colour sensor; see docs/nxt.md).
const { OutputPort } = require('../constants');
const { createRng } = require('../../sim/rng');

const QUANTUM_CM = 1 / 1024; // motion is handed to the world in whole fixed-point units
const QUANTUM_DEG = 1 / 1000;

/**
 * @param {{world: object, profile: object, noise?: {distanceCm?: number, colourRgb?: number}, seed?: number}} options
 * @returns {{source, afterTick, devices, world}} pass as createFirmware({twin, devices: twin.devices})
 */
function createTwin({ world, profile, noise = {}, seed = 1 }) {
  const left = OutputPort[profile.ports.leftMotor];
  const right = OutputPort[profile.ports.rightMotor];
  const wheelCmPerDeg = (Math.PI * (profile.wheelDiameterMm / 10)) / 360;
  const trackCm = profile.trackWidthMm / 10;
  const rng = createRng(seed);
  const jitter = (amount) => (amount > 0 ? (2 * rng.next() - 1) * amount : 0);
  let last = null;
  let travel = 0; // cm and degrees not yet handed to the world (less than one quantum)
  let turn = 0;

  function quantised(value, quantum) {
    return Math.trunc(value / quantum) * quantum;
  }

  function afterTick(outputs) {
    const positions = outputs.positions();
    if (!last) last = positions;
    const dL = (positions[left] - last[left]) * wheelCmPerDeg;
    const dR = (positions[right] - last[right]) * wheelCmPerDeg;
    last = positions;
    if (dL === 0 && dR === 0) return;
    travel += (dL + dR) / 2;
    turn += ((dR - dL) / trackCm) * (180 / Math.PI);
    // Rotate by half the turn, move, rotate the rest: the midpoint rule of §7.4.
    const first = quantised(turn / 2, QUANTUM_DEG);
    if (first !== 0) world.rotate(first);
    turn -= first;
    const move = quantised(travel, QUANTUM_CM);
    if (move !== 0) world.advance(move);
    travel -= move;
    const second = quantised(turn, QUANTUM_DEG);
    if (second !== 0) world.rotate(second);
    turn -= second;
  }

  const clampByte = (v) => Math.max(0, Math.min(255, Math.round(v)));
  const source = {
    touch: () => world.sense().bump,
    colourRgb() {
      const { r, g, b } = world.sense().colourAhead;
      const n = noise.colourRgb || 0;
      return n > 0 ? { r: clampByte(r + jitter(n)), g: clampByte(g + jitter(n)), b: clampByte(b + jitter(n)) } : { r, g, b };
    },
    distanceCm() {
      const d = world.sense().distanceCm;
      return noise.distanceCm > 0 ? Math.max(0, Math.min(255, Math.round(d + jitter(noise.distanceCm)))) : d;
    },
    goalMarker: () => world.sense().goalReached,
  };

  const devices = {
    [portIndex(profile.ports.touch)]: 'touch',
    [portIndex(profile.ports.colour)]: 'colour',
    [portIndex(profile.ports.ultrasonic)]: 'ultrasonic',
    1: 'goal-marker',
  };
  return { source, afterTick, devices, world };
}

function portIndex(name) {
  return Number(String(name).replace(/^S/i, '')) - 1;
}

module.exports = { createTwin, portIndex };
