'use strict';
// The digital twin: the emulated brick's motors drive a robot in a sim arena and its sensors read
// that arena. The wheels' encoder counts (whole degrees, as the NXT's tacho) since the current
// motion segment began become the body's pose: the world goes back to the segment's start and
// spins by half the spin degrees, drives by the straight degrees and spins by the rest (the
// midpoint rule of §7.4), so a finished move is one rounding from its start, exactly as the
// simulator's one-shot move (sim/drive-train.js; docs/nxt.md "What same outcome means"). A wall
// stops the body mid-move and the wheels slip; the sensors read the world during the move.
//
// The twin's sensors mirror the simulator's robot so a tethered run can match `evobot run`:
// the colour sensor reads the spot one step ahead (the simulator's `colour-ahead?` patch), and
// input S2 carries an emulator-only "goal marker" switch, pressed while the body centre is in the
// goal region (a real robot detects its goal with the colour sensor; see docs/nxt.md).
const { OutputPort } = require('../constants');
const { createRng } = require('../../sim/rng');
const { BUMPED } = require('../../sim/motion-codes');
const { NxtLinkError } = require('../errors');
const { abs, max, min, round, sign } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")

/**
 * @param {{world: object, profile: object, noise?: {distanceCm?: number, colourRgb?: number}, seed?: number,
 *   stallAtWalls?: boolean}} options
 *   world: a continuous world (createWorld) with the twin's motion API (saveMotion, restoreMotion,
 *   spinWheels, driveWheels; docs/sim.md); stallAtWalls: a wall that stops the body also stops the
 *   wheels driving it (they stall, as tyres that grip do) instead of letting them slip; the body's
 *   pose is then worked out every ms of motion, to know at once
 * @returns {{source, afterTick, resting, flush, devices, world}} pass as createFirmware({twin, devices: twin.devices})
 */
function createTwin({ world, profile, noise = {}, seed = 1, stallAtWalls = false }) {
  if (world.kind !== 'continuous') {
    throw new NxtLinkError(`the emulated NXT drives in continuous arenas only; '${world.arena.name}' is a ${world.kind} arena`, 'BAD_ARENA');
  }
  const left = OutputPort[profile.ports.leftMotor];
  const right = OutputPort[profile.ports.rightMotor];
  const rng = createRng(seed);
  const jitter = (amount) => (amount > 0 ? (2 * rng.next() - 1) * amount : 0);
  let lastLeft = null; // wheel angles after the previous tick
  let lastRight = null;
  let segment = null; // the running motion: encoder counts and world motion state at its start
  let pushing = false; // driving forwards, a wall stops the body: the bumper is pressed against it
  let blockedTowards = 0; // +1 / −1: a wall stopped the body driving forwards / backwards
  let wasRunning = false;
  let lastCount = null; // the encoder counts after the previous tick
  // The counts the body has not been moved to yet: its pose is a pure function of the segment's
  // start and the counts, so it is worked out only when something looks (a sensor read, the end of
  // the segment, flush()), not every ms.
  let pending = false;
  let pendingLeft = 0;
  let pendingRight = 0;

  function materialise() {
    if (!pending) return;
    const dL = pendingLeft - segment.left;
    const dR = pendingRight - segment.right;
    pending = false;
    const straight = (dL + dR) / 2;
    const spin = (dR - dL) / 2; // right wheel forwards turns the body left (positive)
    world.restoreMotion(segment.start);
    const first = straight === 0 ? spin : spin / 2; // with no translation one spin does it
    if (first !== 0) world.spinWheels(first);
    const code = straight !== 0 ? world.driveWheels(straight) : 0;
    if (spin !== first) world.spinWheels(spin - first);
    // Mostly along the robot (a spin in place turns free of a wall; its pair's small straight error
    // does not stall it).
    blockedTowards = (code & BUMPED) !== 0 && abs(straight) >= abs(spin) ? sign(straight) : 0;
    pushing = blockedTowards > 0;
  }

  function afterTick(outputs) {
    const running = outputs.isRunning(left) || outputs.isRunning(right);
    const ended = wasRunning && !running;
    wasRunning = running;
    const l = outputs.positionOf(left);
    const r = outputs.positionOf(right);
    // The body moves by the encoders' whole-degree counts (a wheel that settles back onto its count
    // does not pull the robot off a wall it pressed); motion is seen on the shaft angles.
    // (Every ms: plain numbers, nothing allocated.)
    const cl = outputs.countOf ? outputs.countOf(left) : round(l);
    const cr = outputs.countOf ? outputs.countOf(right) : round(r);
    if (lastLeft === null) {
      [lastLeft, lastRight] = [l, r];
      lastCount = { left: cl, right: cr };
    }
    const beforeLeft = lastCount.left;
    const beforeRight = lastCount.right;
    lastCount.left = cl;
    lastCount.right = cr;
    if (l === lastLeft && r === lastRight) {
      materialise();
      segment = null;
      pushing = false;
      return;
    }
    if (!segment) segment = { left: beforeLeft, right: beforeRight, start: world.saveMotion() };
    lastLeft = l;
    lastRight = r;
    pending = true;
    pendingLeft = cl;
    pendingRight = cr;
    if (stallAtWalls) {
      // Held while the body is blocked (released as soon as it is not): a held pair stands still,
      // so its segment ends, and the hold lasts while the motors drive on against the wall.
      materialise();
      outputs.hold(left, blockedTowards);
      outputs.hold(right, blockedTowards);
    }
    // A move that ended this ms ends its segment too: a program on the brick may start the next
    // move in the very next ms (no round trip between), which must not merge into this one.
    if (ended) {
      materialise();
      segment = null;
    }
  }

  const clampByte = (v) => max(0, min(255, round(v)));
  const source = {
    // While the wheels turn, the bumper is pressed only once a wall stops the body (not as the body
    // passes within the bumper's range: a robot stopping there would stop short of the simulator's
    // pose); at rest it reads the world.
    touch() {
      materialise();
      return segment ? pushing : world.sense().bump;
    },
    colourRgb() {
      materialise();
      const { r, g, b } = world.sense().colourAhead;
      const n = noise.colourRgb || 0;
      return n > 0 ? { r: clampByte(r + jitter(n)), g: clampByte(g + jitter(n)), b: clampByte(b + jitter(n)) } : { r, g, b };
    },
    distanceCm() {
      materialise();
      const d = world.sense().distanceCm;
      return noise.distanceCm > 0 ? max(0, min(255, round(d + jitter(noise.distanceCm)))) : d;
    },
    goalMarker() {
      materialise();
      return world.sense().goalReached;
    },
  };

  const devices = {
    [portIndex(profile.ports.touch)]: 'touch',
    [portIndex(profile.ports.colour)]: 'colour',
    [portIndex(profile.ports.ultrasonic)]: 'ultrasonic',
    1: 'goal-marker',
  };
  // At rest: a tick with the motors still changes nothing (the firmware may skip such ms).
  const resting = () => segment === null && !wasRunning;
  /** Moves the body to the latest counts (before anyone outside the firmware looks at the world). */
  const flush = materialise;

  // In an arena shared with other bricks (shared-arena.js) the running segment is replayed from its
  // start only while the others stand still: when one moves, the segment starts afresh where the
  // body is (restart), and a body that would meet another moving one is put back (hold).
  function restart() {
    materialise();
    if (segment) segment = { left: lastCount.left, right: lastCount.right, start: world.saveMotion() };
  }

  /**
   * Puts the body back at `saved` (a saveMotion()) and lets it cover only `cm` of its move from
   * there (the wheels slip the rest, or stall with stallAtWalls); driving forwards, the bumper is pressed.
   */
  function hold(saved, cm) {
    materialise();
    if (!segment) return;
    const forward = lastCount.left + lastCount.right > segment.left + segment.right;
    world.restoreMotion(saved);
    if (cm > 0) world.driveWheels((forward ? cm : -cm) / world.driveTrain.cmOfWheelDeg(1));
    blockedTowards = forward ? 1 : -1;
    pushing = forward;
    segment = { left: lastCount.left, right: lastCount.right, start: world.saveMotion() };
  }
  return { source, afterTick, resting, flush, restart, hold, devices, world };
}

function portIndex(name) {
  return Number(String(name).replace(/^S/i, '')) - 1;
}

module.exports = { createTwin, portIndex };
