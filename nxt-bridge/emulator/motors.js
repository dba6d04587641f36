'use strict';
// The three NXT outputs as the firmware runs them every 1 ms (§2.1, §7.3, checklist §9.6):
// regulated speed ≈ power degrees per 100 ms, cumulative tacho goals, synchronised pairs, the three
// counters with their own reset rules, and GETOUTPUTSTATE echoing the commanded fields.
// Load is not modelled: a wheel against a wall keeps turning (it slips), so every limited move ends.
const { OutputMode, RegulationMode, RunState } = require('../constants');

const PORTS = 3;

function createMotor() {
  return {
    // Commanded fields (the IOMap values GETOUTPUTSTATE echoes).
    power: 0, mode: 0, regulationMode: 0, turnRatio: 0, runState: RunState.IDLE, tachoLimit: 0,
    position: 0, // wheel angle in degrees, continuous
    tachoZero: 0, blockZero: 0, rotationZero: 0,
    goal: 0, // absolute goal of the firmware's cumulative tacho-limit logic
    limited: false, // the running move stops at `goal`
    speed: 0, // degrees per ms, signed
    coastLeft: 0, // degrees still to coast after a limited move (overshoot model)
    coastDirection: 0,
    pending: null, // a SETOUTPUTSTATE taking effect on the next tick
  };
}

const counter = (m, zero) => Math.round(m.position) - zero;

/**
 * @param {{overshootDeg?: number}} [options] overshootDeg: degrees a wheel coasts past its goal at power 100
 *   (scaled by |power|/100); 0 stops exactly on the goal.
 */
function createOutputs({ overshootDeg = 0 } = {}) {
  const motors = Array.from({ length: PORTS }, createMotor);

  function set(port, fields) {
    motors[port].pending = { ...fields };
  }

  function apply(m) {
    const f = m.pending;
    m.pending = null;
    Object.assign(m, {
      power: f.power, mode: f.mode, regulationMode: f.regulationMode, turnRatio: f.turnRatio,
      runState: f.runState, tachoLimit: f.tachoLimit,
    });
    const on = (f.mode & OutputMode.MOTOR_ON) !== 0 && f.runState !== RunState.IDLE;
    if (!on || f.power === 0) {
      m.speed = 0;
      m.limited = false;
      m.coastLeft = 0;
      if (!on) m.runState = RunState.IDLE;
      return;
    }
    m.coastLeft = 0;
    m.speed = f.power / 100;
    if (f.tachoLimit > 0) {
      if (!m.limited) m.goal = Math.round(m.position);
      m.goal += Math.sign(f.power) * f.tachoLimit;
      m.limited = true;
    } else {
      m.limited = false;
    }
  }

  const synced = (m) => m.speed !== 0 && (m.mode & OutputMode.REGULATED) !== 0 && m.regulationMode === RegulationMode.MOTOR_SYNC;

  /** The first running port in SYNC mode from `from` on, or −1 (no allocation: it runs every ms). */
  function firstSynced(from) {
    for (let p = from; p < PORTS; p++) if (synced(motors[p])) return p;
    return -1;
  }

  function finish(m) {
    m.runState = RunState.IDLE;
    m.coastLeft = overshootDeg * Math.abs(m.speed);
    m.coastDirection = Math.sign(m.speed);
    m.speed = 0;
  }

  // Moves one motor by `speed` degrees this ms; true if it reached its goal.
  function step(m, speed) {
    const next = m.position + speed;
    if (m.limited && (speed > 0 ? next >= m.goal : next <= m.goal)) {
      m.position = overshootDeg > 0 ? next : m.goal;
      return true;
    }
    m.position = next;
    if (!m.limited) m.goal = Math.round(m.position); // running forever: the goal follows the position
    return false;
  }

  // Nothing commanded, nothing turning or coasting: most of the brick's milliseconds between moves.
  const still = (m) => m.pending === null && m.speed === 0 && m.coastLeft <= 0;

  function tick() {
    if (motors.every(still)) return;
    for (const m of motors) if (m.pending) apply(m);
    // The synchronised pair (§2.1): the lowest two running ports in SYNC mode; MotorOne is the lower.
    const first = firstSynced(0);
    const twoPort = first < 0 ? -1 : firstSynced(first + 1);
    const onePort = twoPort < 0 ? -1 : first;
    if (onePort >= 0) {
      const one = motors[onePort];
      const two = motors[twoPort];
      const turn = Math.max(-100, Math.min(100, one.turnRatio));
      const slow = one.speed * (1 - Math.abs(turn) / 50);
      // Positive turn slows MotorOne; the limit is tested on the faster motor.
      const [leader, follower, followerSpeed] = turn > 0 ? [two, one, slow] : [one, two, turn < 0 ? slow : one.speed];
      const done = step(leader, leader.speed);
      // The sync regulator keeps BlockTachoCount(follower) = ratio × BlockTachoCount(leader); we model it
      // as ideal but with a bounded catch-up speed, which also absorbs the 1 ms the pair's two
      // telegrams are apart.
      const ratio = followerSpeed / leader.speed;
      const target = follower.blockZero + ratio * (leader.position - leader.blockZero);
      const reach = 2 * Math.abs(leader.speed);
      follower.position += Math.max(-reach, Math.min(reach, target - follower.position));
      if (done) {
        // The firmware copies TachoCount and the goal of one motor to the other (§2.1).
        follower.tachoZero = Math.round(follower.position) - counter(leader, leader.tachoZero);
        follower.goal = leader.goal - leader.tachoZero + follower.tachoZero; // the same goal in TachoCount terms
        follower.limited = leader.limited;
        finish(leader);
        finish(follower);
      }
    }
    for (let p = 0; p < PORTS; p++) {
      if (p === onePort || p === twoPort) continue; // the pair has moved
      const m = motors[p];
      if (m.speed !== 0) {
        if (step(m, m.speed)) finish(m);
      } else if (m.coastLeft > 0) {
        const d = Math.min(m.coastLeft, 0.5);
        m.position += m.coastDirection * d;
        m.coastLeft -= d;
      }
    }
  }

  /** GETOUTPUTSTATE's fields (§2). */
  function state(port) {
    const m = motors[port];
    return {
      port, power: m.power, mode: m.mode, regulationMode: m.regulationMode, turnRatio: m.turnRatio,
      runState: m.runState, tachoLimit: m.tachoLimit,
      tachoCount: counter(m, m.tachoZero), blockTachoCount: counter(m, m.blockZero),
      rotationCount: counter(m, m.rotationZero),
    };
  }

  /** RESETMOTORPOSITION: relative → BlockTachoCount, else RotationCount; never TachoCount (§2). */
  function resetPosition(port, relative) {
    const m = motors[port];
    if (relative) m.blockZero = Math.round(m.position);
    else m.rotationZero = Math.round(m.position);
  }

  /** UPDATERESETCOUNT (0x21): zeroes TachoCount and cancels the goal. */
  function resetCount(port) {
    const m = motors[port];
    m.tachoZero = Math.round(m.position);
    m.goal = Math.round(m.position);
    m.limited = false;
  }

  /** Program start/stop (§7.5): coast and reset all three counters. */
  function resetAll() {
    motors.forEach((m, p) => {
      Object.assign(m, { power: 0, mode: 0, regulationMode: 0, turnRatio: 0, runState: 0, tachoLimit: 0, speed: 0, pending: null });
      resetCount(p);
      m.blockZero = m.rotationZero = m.tachoZero;
    });
  }

  return {
    set, tick, state, resetPosition, resetCount, resetAll,
    /** A wheel's continuous angle in degrees (what the digital twin turns into motion). */
    positionOf: (port) => motors[port].position,
    /** Signed degrees per ms actually commanded (ActualSpeed in the IOMap is this × 100). */
    speedOf: (port) => motors[port].speed,
    isRunning: (port) => motors[port].speed !== 0,
  };
}

module.exports = { createOutputs, PORTS };
