'use strict';
// The two wheels of a tethered NXT driven to whole-degree targets on the stock firmware, so that
// every move ends on the wheel counts the simulator's drive train gives (sim/drive-train.js).
//
// The targets are cumulative (the sum of the moves asked for, as the simulator's pose is): a move
// drives the wheels to them from wherever the wheels are, so an error is never carried on. Real
// motors do not stop on a tacho limit: the firmware coasts at the limit and the wheel runs on
// (tens of degrees at full power), and a synchronised pair ends a degree or two apart. So a move is
// - the main move: one synchronised, tacho-limited move at the profile's power that asks for the
//   run-on learnt from the earlier moves of its kind less;
// - then, once the wheels have settled, corrections read from the tacho counts: a slow synchronised
//   move for a residual of more than a few degrees, else each wheel alone "creeps" the last degrees
//   at the lowest power that turns it (found by raising it from a stall, lowered again after an
//   overshoot), which is too little to run on. Up to CORRECTION_PASSES of them, until the counts
//   equal the targets.
// A move stopped early (the bumper, stop(), wheels stalled against a wall) keeps where the wheels
// are along the robot but not a heading change from wheels that stopped unequally: the spin between
// the wheels is put back, as the simulator's body stops at a wall without turning.
// Pure (link and clock passed in): runs in Node and the app.
const { OutputPort, OutputMode, RegulationMode, RunState } = require('./constants');
const { NxtLinkError } = require('./errors');

const COAST_ALL = Object.freeze({
  port: OutputPort.ALL, power: 0, mode: OutputMode.COAST, regulationMode: 0, turnRatio: 0, runState: RunState.IDLE, tachoLimit: 0,
});
const CORRECTION_POWER = 20; // a synchronised correction: slow enough that its own run-on is a few degrees
const CORRECTION_PASSES = 6;
const CREEP_MAX_DEG = 8; // residuals up to this are crept away wheel by wheel
const CREEP_FIRST_POWER = 5; // about where an unloaded NXT motor starts to turn; raised while it stalls
const CREEP_MAX_POWER = 40;
const CREEP_STALL_MS = 250; // a creeping wheel whose count has not moved for this long is stalled
const MOVE_STALL_MS = 500; // a move whose wheels have not moved for this long is held by a wall
const SETTLE_READS = 50;

/**
 * @param {object} options
 * @param {object} options.link from createLink
 * @param {number} options.left output port of the left wheel
 * @param {number} options.right output port of the right wheel
 * @param {number} options.power the main moves' power (the profile's motorPower)
 * @param {number} options.pollMs pause between two wheel readings while a move runs
 * @param {function(): Promise<{left, right}>} options.readWheels sensors.readWheels of both wheels (the
 *   robot's odometry follows every reading)
 * @param {function(): boolean} options.stopRequested true once stop() has set the motors coasting
 */
function createWheelMoves({ link, left, right, power, pollMs, readWheels, stopRequested }) {
  const clock = link.clock;
  // Positive turn ratio slows MotorOne (the lower port): with the left wheel as MotorOne, +100 spins left.
  const leftSpinRatio = left < right ? 100 : -100;
  let target = null; // {left, right} RotationCount degrees
  let last = null; // the latest reading
  // Degrees a wheel runs on after the firmware ends a move, per power and kind of move, learnt from
  // the moves so far: the next such move asks for that much less.
  const runOn = new Map();
  // Per wheel: the power it creeps at, and the highest power it stalled at.
  const creep = { left: { power: CREEP_FIRST_POWER, stalled: 0 }, right: { power: CREEP_FIRST_POWER, stalled: 0 } };

  async function read() {
    last = await readWheels();
    if (!target) target = { left: last.left.rotationCount, right: last.right.rotationCount };
    return last;
  }

  const coast = () => link.send('setOutputState', COAST_ALL);

  // Degrees each wheel is short of its target.
  const shortBy = () => ({ left: target.left - last.left.rotationCount, right: target.right - last.right.rotationCount });

  /** Drives both wheels to the targets, main move then corrections: resolves {interrupted}. */
  async function toTarget({ kind, until }) {
    if (!last) await read();
    const outcome = await syncMove({ kind, until, speed: power });
    if (outcome.interrupted) keepHeading();
    for (let pass = 0; pass < CORRECTION_PASSES && !stopRequested(); pass++) {
      const e = shortBy();
      if (e.left === 0 && e.right === 0) break;
      if (Math.max(Math.abs(e.left), Math.abs(e.right)) > CREEP_MAX_DEG) {
        const along = (e.left + e.right) / 2;
        const spin = (e.right - e.left) / 2;
        await syncMove({ kind: Math.abs(spin) > Math.abs(along) ? 'spin' : 'straight', speed: CORRECTION_POWER });
      } else {
        await creepWheels(e);
      }
    }
    return outcome;
  }

  // After a move stopped early: the targets become where the wheels are, with the spin between
  // them as it was meant to be (the nearest whole degrees each side).
  function keepHeading() {
    const l = last.left.rotationCount;
    const r = last.right.rotationCount;
    const e = (r - l) - (target.right - target.left);
    target = { left: l + Math.ceil(e / 2), right: r - Math.floor(e / 2) };
  }

  /**
   * One synchronised, tacho-limited move (§7.1, §7.2) towards the targets: along the robot or in
   * spin. It starts from a known goal: a coast (it also ends a finished pair's synchronisation,
   * which would otherwise end the new move at once) and UPDATERESETCOUNT (the firmware's goal is
   * cumulative and survives a coast, §12), then the block counters (the sync error is computed
   * from them), then both motors: one burst, so the pair starts together.
   */
  async function syncMove({ kind, until, speed }) {
    const e = shortBy();
    const wanted = kind === 'spin' ? (e.right - e.left) / 2 : (e.left + e.right) / 2;
    const key = `${kind}:${speed}`;
    const limit = Math.round(Math.abs(wanted) - (runOn.get(key) || 0));
    if (limit <= 0) return { interrupted: false };
    const signed = kind === 'spin' ? speed : Math.sign(wanted) * speed;
    const turnRatio = kind === 'spin' ? Math.sign(wanted) * leftSpinRatio : 0;
    const drive = (p) => ['setOutputState', {
      port: p, power: signed, mode: OutputMode.MOTOR_ON | OutputMode.REGULATED, regulationMode: RegulationMode.MOTOR_SYNC,
      turnRatio, runState: RunState.RUNNING, tachoLimit: limit,
    }];
    const start = last;
    await link.sendBurst([
      ['setOutputState', COAST_ALL],
      ['updateResetCount', { port: left }], ['updateResetCount', { port: right }],
      ['resetMotorPosition', { port: left, relative: true }], ['resetMotorPosition', { port: right, relative: true }],
      drive(Math.min(left, right)), drive(Math.max(left, right)),
    ]);
    const stopsAt = clock.now() + (limit / (Math.abs(signed) / 100)) * 3 + 5000;
    const outcome = await follow(kind === 'straight' && signed > 0 ? until : null, stopsAt);
    await settle();
    if (!outcome.interrupted) {
      const dL = last.left.rotationCount - start.left.rotationCount;
      const dR = last.right.rotationCount - start.right.rotationCount;
      const moved = kind === 'spin' ? (dR - dL) / 2 : (dL + dR) / 2;
      const seen = Math.abs(moved) - limit;
      runOn.set(key, Math.max(0, runOn.has(key) ? (runOn.get(key) + seen) / 2 : seen));
    }
    return outcome;
  }

  // Polls the wheels until the brick reports both idle, the condition holds, stop() is called, the
  // wheels stall (a wall holds them: the move ends there, as the simulator's body stops at a wall,
  // and the motors no longer push) or the move overruns its time.
  async function follow(until, stopsAt) {
    let before = last;
    let movedAt = clock.now();
    for (;;) {
      await clock.sleep(pollMs);
      const wheels = await read();
      if (stopRequested()) return { interrupted: true }; // stop() has already set the motors coasting
      if (!wheels.left.running && !wheels.right.running) return { interrupted: false };
      if (until && (await until())) {
        await coast();
        return { interrupted: true };
      }
      if (wheels.left.rotationCount !== before.left.rotationCount || wheels.right.rotationCount !== before.right.rotationCount) {
        before = wheels;
        movedAt = clock.now();
      } else if (clock.now() - movedAt > MOVE_STALL_MS) {
        await coast();
        return { interrupted: true };
      }
      if (clock.now() > stopsAt) {
        await coast();
        await settle();
        keepHeading();
        throw new NxtLinkError('the move did not finish in time (wheels blocked?)', 'MOVE_TIMEOUT');
      }
    }
  }

  /**
   * Each wheel that is off by a few degrees turns alone, unregulated (the speed regulator would
   * push the power up and run on), by exactly its error at its creep power. A wheel that does not
   * turn within CREEP_STALL_MS is stopped and creeps one power higher next time; one that ran past
   * its target creeps one lower (never down to a power it stalled at).
   */
  async function creepWheels(e) {
    const wheels = ['left', 'right'].filter((w) => e[w] !== 0);
    const portOf = { left, right };
    const start = last;
    await link.sendBurst([
      ['setOutputState', COAST_ALL],
      ...wheels.map((w) => ['updateResetCount', { port: portOf[w] }]),
      ...wheels.map((w) => ['setOutputState', {
        port: portOf[w], power: Math.sign(e[w]) * creep[w].power, mode: OutputMode.MOTOR_ON, regulationMode: RegulationMode.IDLE,
        turnRatio: 0, runState: RunState.RUNNING, tachoLimit: Math.abs(e[w]),
      }]),
    ]);
    const movedAt = { left: clock.now(), right: clock.now() };
    let before = last;
    const stalled = new Set();
    for (;;) {
      await clock.sleep(pollMs);
      const now = await read();
      if (stopRequested()) return;
      const running = wheels.filter((w) => now[w].running && !stalled.has(w));
      if (running.length === 0) break;
      for (const w of running) {
        if (now[w].rotationCount !== before[w].rotationCount) movedAt[w] = clock.now();
        else if (clock.now() - movedAt[w] > CREEP_STALL_MS) stalled.add(w);
      }
      before = now;
      if (running.every((w) => stalled.has(w))) break;
    }
    if (stalled.size) await coast();
    await settle();
    for (const w of wheels) {
      const c = creep[w];
      const moved = Math.abs(last[w].rotationCount - start[w].rotationCount);
      if (stalled.has(w) && moved === 0) {
        c.stalled = Math.max(c.stalled, c.power);
        c.power = Math.min(CREEP_MAX_POWER, c.power + 1);
      } else if (moved > Math.abs(e[w]) && c.power - 1 > c.stalled) {
        c.power -= 1;
      }
    }
  }

  // A coasting wheel runs on (§12): waits until two readings in a row agree.
  async function settle() {
    let before = last;
    for (let i = 0; i < SETTLE_READS; i++) {
      const wheels = await read();
      if (wheels.left.rotationCount === before.left.rotationCount && wheels.right.rotationCount === before.right.rotationCount) return;
      before = wheels;
      await clock.sleep(pollMs);
    }
  }

  return {
    /** Reads the wheels (the first reading sets the targets to where they are). */
    read,
    /** Both wheels `deg` further (negative: backwards); `until()` true stops a forward move. */
    straight(deg, until) {
      target = { left: target.left + deg, right: target.right + deg };
      return toTarget({ kind: 'straight', until });
    },
    /** Spins by `deg` wheel degrees each (right wheel forwards = turning left). */
    spin(deg) {
      target = { left: target.left - deg, right: target.right + deg };
      return toTarget({ kind: 'spin' });
    },
    /** The motors coast (one telegram for all, so both wheels stop in the same firmware tick). */
    coast,
  };
}

module.exports = { createWheelMoves, COAST_ALL };
