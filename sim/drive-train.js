'use strict';
// The drive train: what whole wheel degrees a move or a turn becomes for a robot profile, and
// what pose change those degrees give. One module for the simulator (continuous-world.js), the
// tethered robot (nxt-bridge/robot.js, its tacho limits) and the emulator's digital twin
// (nxt-bridge/emulator/twin.js), so the three agree by construction: an NXT motor can only turn
// by whole encoder degrees, and so does the simulated robot. Pure (no DOM, no Node built-ins).
//
// Straight moves round per move (every `forward` is the same displacement, which the simulator's
// cycle detector relies on). Turns round the *cumulative* turn since the start heading: the
// physical heading is start + round(turn·W/D)·D/W, a pure function of the intended heading; with
// the default 40 mm wheels on a 155 mm track a full turn is exactly 1395 wheel degrees, so four
// right turns return exactly. See docs/sim.md "Whole wheel degrees".

const MILLI = 1000; // intended headings are kept in milli-degrees (integers)

/** Rounds half away from zero, so +v and −v round to exact opposites (a move and its reverse cancel). */
function roundSymmetric(v) {
  return v < 0 ? -Math.round(-v) : Math.round(v);
}

function createDriveTrain(profile) {
  const { wheelDiameterMm, trackWidthMm } = profile;
  if (!(wheelDiameterMm > 0) || !(trackWidthMm > 0)) {
    throw new RangeError(`profile wheelDiameterMm and trackWidthMm must be positive numbers, got ${wheelDiameterMm} and ${trackWidthMm}`);
  }
  const degPerCm = 360 / (Math.PI * (wheelDiameterMm / 10));
  // A spin turns the wheels in opposite directions by N degrees each; the body turns N·D/W (§7.2).
  const spinPerFullTurn = (360 * trackWidthMm) / wheelDiameterMm;
  // Only when a full turn is a whole number of wheel degrees can spins be reduced exactly.
  const fullTurnWhole = Number.isInteger(spinPerFullTurn) ? spinPerFullTurn : 0;

  /** Whole wheel degrees (signed, both wheels) for a straight move of cm (negative: backwards). */
  function straightWheelDeg(cm) {
    return roundSymmetric(cm * degPerCm);
  }

  /** The distance in cm that `wheelDeg` degrees of both wheels cover. */
  function cmOfWheelDeg(wheelDeg) {
    return wheelDeg / degPerCm;
  }

  /** What a commanded straight move of cm actually covers: its whole wheel degrees. */
  function straightCm(cm) {
    return cmOfWheelDeg(straightWheelDeg(cm));
  }

  /**
   * Whole spin degrees (each wheel, right wheel forward = positive = turning left) that turn the
   * body by `turnMilli` milli-degrees from the start heading. Math.round is shift-invariant, so a
   * turn that differs by whole revolutions differs by whole revolutions of spin.
   */
  function spinWheelDeg(turnMilli) {
    return Math.round((turnMilli * trackWidthMm) / (wheelDiameterMm * MILLI));
  }

  /** Spin degrees reduced to one revolution when that is exact (the same heading, the same number). */
  function reduceSpin(spin) {
    if (fullTurnWhole === 0) return spin;
    const r = spin % fullTurnWhole;
    return r < 0 ? r + fullTurnWhole : r;
  }

  /** The body's heading change, in degrees, for `spin` spin degrees (reduced first: same spin, same float). */
  function turnDegOfSpin(spin) {
    return (reduceSpin(spin) * wheelDiameterMm) / trackWidthMm;
  }

  return {
    degPerCm,
    spinPerFullTurn,
    /** 0 when a full turn is not a whole number of wheel degrees (a calibrated profile): see docs/sim.md. */
    fullTurnWhole,
    straightWheelDeg,
    cmOfWheelDeg,
    straightCm,
    spinWheelDeg,
    reduceSpin,
    turnDegOfSpin,
  };
}

module.exports = { createDriveTrain, roundSymmetric, MILLI };
