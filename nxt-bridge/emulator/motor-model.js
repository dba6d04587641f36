'use strict';
// The physical NXT motors behind the Output module: each ms, the PWM the firmware hands over
// (ActualSpeed, −100..100) becomes shaft degrees, which the encoder reports as whole counts.
//
// Realistic (the default): the shaft speed follows the PWM with a first-order lag (the motor and
// the robot's inertia), a dead band at small PWM (friction: below it a stopped motor stays
// stopped), and a faster stop when the off-phase is shorted (BRAKE). So a coasting wheel, whose
// PWM the firmware ramps down by 1 per ms, runs on: at power 75 it overshoots a limit by some
// tens of degrees, as real NXT motors do (docs/nxt.md, "Realistic defaults", gives the figures).
//
// Ideal (`ideal: true`, the fast tests' twin): the shaft turns at exactly the speed the firmware
// aims at (TargetSpeed degrees per 100 ms: a perfect regulator), a synchronised pair keeps its
// BlockTachoCount ratio exactly, a limited move stops exactly on its goal, and a wheel stops the
// ms its motor goes idle. Only the physics is ideal; the firmware's state machine is the same.

const { abs, max, min } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")

const DEFAULTS = Object.freeze({
  degPerMsAtFullPwm: 0.9, // ≈ 150 rpm unloaded at PWM 100 on a 7.2–8 V battery
  lagMs: 20, // time constant of the shaft speed following the PWM (motor + robot inertia)
  brakeLagMs: 6, // with the off-phase shorted the motor stops much faster
  deadBandPwm: 6, // below this PWM a stopped motor does not start (static friction)
});

function createMotorModel(options = {}) {
  const { ideal = false } = options;
  const p = { ...DEFAULTS, ...options };
  const motors = Array.from({ length: 3 }, () => ({ angle: 0, counted: 0, speed: 0, brake: false, blockAngle: 0, heldAgainst: 0 }));

  // Whole encoder counts since the last ms: like a quadrature encoder, the count moves on when the
  // shaft has turned a whole degree past it, either way (so a goal is reached exactly on it).
  // (Every ms of motion: one array, reused, read at once by the caller.)
  const delta = motors.map(() => 0);
  function counts() {
    for (let n = 0; n < motors.length; n++) {
      const m = motors[n];
      const before = m.counted;
      while (m.angle >= m.counted + 1) m.counted += 1;
      while (m.angle <= m.counted - 1) m.counted -= 1;
      delta[n] = m.counted - before;
    }
    return delta;
  }

  function realisticStep(drives) {
    for (let n = 0; n < drives.length; n++) {
      const { pwm } = drives[n];
      const m = motors[n];
      const driven = abs(pwm) >= p.deadBandPwm || m.speed !== 0;
      const target = driven ? pwm * (p.degPerMsAtFullPwm / 100) : 0;
      const lag = m.brake && abs(target) < abs(m.speed) ? p.brakeLagMs : p.lagMs;
      m.speed += (target - m.speed) / lag;
      // Friction stops a slow, undriven shaft.
      if (abs(pwm) < p.deadBandPwm && abs(m.speed) < 0.01) m.speed = 0;
      // A wheel held by a load (the twin's wall) stalls while it is driven towards it.
      if (m.heldAgainst !== 0) {
        if (pwm * m.heldAgainst <= 0) m.heldAgainst = 0; // no longer driven into the load
        else if (m.speed * m.heldAgainst > 0) m.speed = 0;
      }
      m.angle += m.speed;
    }
    return counts();
  }

  // Turns an ideal motor by `degrees`, but not past its goal when the goal lies ahead (the encoder
  // counts whole degrees, so the goal is a whole angle); true when it is on its goal.
  function turnIdeal(n, degrees, d) {
    const m = motors[n];
    let next = m.angle + degrees;
    if (d.limited) {
      const stop = m.counted + (d.goal - d.count);
      const ahead = degrees > 0 ? stop >= m.angle : stop <= m.angle;
      if (ahead && (degrees > 0 ? next >= stop : next <= stop)) next = stop;
    }
    m.speed = next - m.angle;
    m.angle = next;
    return d.limited && next === m.counted + (d.goal - d.count);
  }

  const exactBlock = (k) => motors[k].angle - motors[k].blockAngle;

  function idealStep(drives) {
    let done = 0; // bit n: motor n has turned this ms
    for (let n = 0; n < drives.length; n++) {
      const d = drives[n];
      if (!d.pair || (done & (1 << n)) || d.pair[0] !== n) continue;
      const oneN = d.pair[0];
      const twoN = d.pair[1];
      const one = drives[oneN];
      const turn = max(-100, min(100, one.turn));
      const slowFactor = 1 - abs(turn) / 50;
      // Positive turn slows MotorOne and the limit is tested on the faster motor.
      const leaderN = turn > 0 ? twoN : oneN;
      const followerN = turn > 0 ? oneN : twoN;
      const ratio = turn !== 0 ? slowFactor : 1;
      const leader = drives[leaderN];
      const arrived = turnIdeal(leaderN, leader.speed / 100, leader);
      // The follower holds BlockTachoCount(follower) = ratio × BlockTachoCount(leader) (in exact
      // degrees turned since the block counters were reset), catching up at a bounded speed (the
      // pair's two telegrams arrive 1 ms apart).
      const follower = motors[followerN];
      const reach = 2 * abs(leader.speed / 100);
      const wanted = ratio * exactBlock(leaderN) - exactBlock(followerN);
      // The move ends this ms: an ideal regulator has no error left.
      follower.angle += arrived ? wanted : max(-reach, min(reach, wanted));
      done |= (1 << oneN) | (1 << twoN);
    }
    for (let n = 0; n < drives.length; n++) {
      const d = drives[n];
      if (done & (1 << n)) continue;
      if (d.moving && d.speed !== 0) {
        turnIdeal(n, d.speed / 100, d);
      } else {
        // An ideal wheel comes to rest on its count, so every move starts from a whole degree.
        const m = motors[n];
        m.angle = m.counted;
        m.speed = 0;
      }
    }
    return counts();
  }

  return {
    /**
     * One ms. drives[n]: {pwm} and, for the ideal motor, the firmware's intent {moving, speed,
     * limited, goal, count, block, turn, pair}. Returns the encoder counts of this ms per motor.
     */
    step: (drives) => (ideal ? idealStep(drives) : realisticStep(drives)),
    setBrake(n, on) { motors[n].brake = on; },
    /**
     * A load stops the shaft from turning in `direction` (+1 forwards, −1 backwards; 0 lets go) until
     * the PWM no longer drives it that way: the wheel stalls (realistic motors only; an ideal one slips).
     */
    hold(n, direction) { motors[n].heldAgainst = direction; },
    angleOf: (n) => motors[n].angle,
    /** The encoder's whole-degree count (what the firmware's counters add up). */
    countOf: (n) => motors[n].counted,
    /** BlockTachoCount was reset: the ideal sync follower measures from this angle. */
    markBlock(n) { motors[n].blockAngle = motors[n].angle; },
    still: () => motors[0].speed === 0 && motors[1].speed === 0 && motors[2].speed === 0,
  };
}

module.exports = { createMotorModel, MOTOR_DEFAULTS: DEFAULTS };
