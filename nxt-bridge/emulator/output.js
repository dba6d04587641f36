'use strict';
// The Output module of firmware 1.29 (c_output.c over d_output.c), run once per firmware ms.
//
// What it reproduces:
// - The IOMap (`outputs[p]`, the firmware's field names, 100 bytes by ioMap()) is what remote
//   commands and a program write; `Flags` say what to apply on the next ms, in the firmware's order
//   (reset rotation, reset count, reset block, speed, tacho limit, mode, PID values).
// - The motor controller's own state per motor: the run states (RAMPUP, RUNNING, RAMPDOWN, IDLE and
//   the 1 ms HOLD), and the cumulative tacho goal (MotorTachoCountToRun): a limit is added to it
//   (in the direction of the set speed); it follows the position only while RUNNING without a limit;
//   a coast does not touch it; only UPDATE_RESET_COUNT (and program start/stop, which sets it) resets
//   it. So a move stopped early leaves its unreached goal, and the next limited move adds to it.
// - Speed regulation (the PID every 100 ms on the degrees of the last 100 ms), the synchronised pair
//   (MotorOne = the lower port, error from BlockTachoCount, the limit on the faster motor when
//   turning, count and goal copied across at the end), and idle control: coast, PWM ramped down by
//   1 per ms, so the wheel runs on after a coast and after a limited move.
// - ActualSpeed is the PWM handed to the motor; a motor model (motor-model.js) turns it into degrees.
const { createMotorModel } = require('./motor-model');

const PORTS = 3;
const IOMAP_BYTES = 100; // 3 × 32-byte OUTPUT, PwnFreq at 96, padded to a word
const Flag = Object.freeze({
  UPDATE_MODE: 0x01, UPDATE_SPEED: 0x02, UPDATE_TACHO_LIMIT: 0x04, UPDATE_RESET_COUNT: 0x08,
  UPDATE_PID_VALUES: 0x10, UPDATE_RESET_BLOCK_COUNT: 0x20, UPDATE_RESET_ROTATION_COUNT: 0x40, PENDING_UPDATES: 0x80,
});
const Mode = Object.freeze({ MOTORON: 0x01, BRAKE: 0x02, REGULATED: 0x04 });
const Run = Object.freeze({ IDLE: 0x00, RAMPUP: 0x10, RUNNING: 0x20, RAMPDOWN: 0x40, HOLD: 0x60 });
const Reg = Object.freeze({ IDLE: 0, REGULATED: 1, SYNC: 2 }); // REGULATION_MODE_* = REGSTATE_* bits
const DEFAULT_PID = { P: 96, I: 32, D: 32 };
const REG_CONST_DIV = 32;
const REGULATION_TIME = 100;
const MIN_MOVEMENT_POWER = 10;
const MAX_COUNT_TO_RUN = 10000000;

const OTHERS = [[1, 2], [0, 2], [0, 1]];
const PAIRS = [[null, Object.freeze([0, 1]), Object.freeze([0, 2])], [null, null, Object.freeze([1, 2])]];
// Not global lookups: they run every brick ms (docs/nxt.md, "Test speed"). trunc: C's integer division.
const { abs, max, min, trunc } = Math;
const QUIET_FOREVER = Infinity;
const clamp = (v, lo, hi) => max(lo, min(hi, v));
const towardsZero = (v) => (v > 0 ? v - 1 : v < 0 ? v + 1 : v);
const sbyte = (v) => ((((v | 0) + 128) & 0xff) - 128);

function newIoMapOutput() {
  return {
    TachoCnt: 0, BlockTachoCount: 0, RotationCount: 0, TachoLimit: 0, MotorRPM: 0, Flags: 0, Mode: 0, Speed: 0,
    ActualSpeed: 0, RegPParameter: DEFAULT_PID.P, RegIParameter: DEFAULT_PID.I, RegDParameter: DEFAULT_PID.D,
    RunState: Run.IDLE, RegMode: Reg.IDLE, Overloaded: 0, SyncTurnParameter: 0,
  };
}

function newMotorData() {
  return {
    setSpeed: 0, targetSpeed: 0, actualSpeed: 0, turn: 0, P: DEFAULT_PID.P, I: DEFAULT_PID.I, D: DEFAULT_PID.D,
    regTime: 0, runState: Run.IDLE, regMode: Reg.IDLE, overloaded: 0, runForever: true,
    rampDownCount: 0, rampDownIncrement: 0, rampUpCount: 0, rampUpIncrement: 0, accError: 0, oldPositionError: 0,
    delta: 0, count: 0, goal: 0, block: 0, rampOld: 0, rampStart: 0, rotation: 0,
  };
}

/**
 * @param {{ideal?: boolean, motor?: object}} [options] ideal: the motors turn exactly as commanded
 *   (no inertia, no run-on); motor: motor-model parameters
 */
function createOutput(options = {}) {
  const outputs = Array.from({ length: PORTS }, newIoMapOutput);
  const motors = Array.from({ length: PORTS }, newMotorData);
  const sync = { dif: 0, turn: 0, oldError: 0, accError: 0 };
  let pwnFreq = 8;
  const model = createMotorModel({ ideal: options.ideal, ...options.motor });
  const isSync = (m) => (m.regMode & Reg.SYNC) !== 0;

  // The pair a synchronised motor belongs to ([one, two], lower port first), or null (dOutputSync*).
  // Runs every ms of a synchronised move: the pairs are constants, nothing is allocated.
  function pairOf(n) {
    const [a, b] = OTHERS[n];
    const partner = isSync(motors[a]) ? a : isSync(motors[b]) ? b : -1;
    if (partner < 0) return null;
    return n < partner ? PAIRS[n][partner] : PAIRS[partner][n];
  }

  function resetTachoLimit(n) {
    const pair = isSync(motors[n]) ? pairOf(n) : null;
    for (const p of pair || [n]) {
      motors[p].count = 0;
      motors[p].goal = 0;
    }
    if (motors[n].runForever) motors[n].runForever = false;
  }

  function enableRegulation(n, regMode) {
    const m = motors[n];
    m.regMode = regMode;
    if ((regMode & Reg.REGULATED) && m.setSpeed === 0 && m.runState !== Run.RAMPDOWN) {
      m.accError = 0;
      m.oldPositionError = 0;
    }
    if ((regMode & Reg.SYNC) && m.runState !== Run.RAMPDOWN) Object.assign(sync, { dif: 0, turn: 0, oldError: 0, accError: 0 });
  }

  function setTachoLimit(n, limit) {
    const m = motors[n];
    if (limit === 0) {
      m.runForever = true;
      return;
    }
    m.runForever = false;
    const forwards = m.setSpeed === 0 ? m.targetSpeed > 0 : m.setSpeed > 0;
    m.goal += forwards ? limit : -limit;
  }

  function startRamp(m, speed, turn, kind) {
    m.setSpeed = speed;
    m.turn = turn;
    m.rampStart = m.count;
    if (kind === Run.RAMPUP) {
      m.rampUpIncrement = 0;
      m.rampUpCount = 0;
    } else {
      m.rampDownIncrement = 0;
      m.rampDownCount = 0;
    }
  }

  function setSpeed(n, state, speed, turn) {
    const m = motors[n];
    if (m.setSpeed === speed && m.runState === state && state !== Run.IDLE && m.turn === turn) return;
    if (m.targetSpeed === 0) {
      m.accError = 0;
      m.oldPositionError = 0;
      m.regTime = 0;
      m.delta = 0;
    }
    let next = state;
    if (state === Run.IDLE) {
      m.regMode = Reg.IDLE;
    } else if (state === Run.RAMPUP) {
      if (m.setSpeed === 0 || (speed > 0 ? m.setSpeed < speed : m.setSpeed > speed)) startRamp(m, speed, turn, Run.RAMPUP);
      else next = Run.RUNNING;
    } else if (state === Run.RUNNING) {
      m.setSpeed = speed;
      m.targetSpeed = speed;
      m.turn = turn;
      if (speed === 0) next = Run.HOLD;
    } else if (state === Run.RAMPDOWN) {
      const done = m.targetSpeed >= 0 ? m.setSpeed <= speed : m.setSpeed >= speed;
      if (done) next = Run.RUNNING;
      else startRamp(m, speed, turn, Run.RAMPDOWN);
    }
    m.runState = next;
    m.overloaded = 0;
  }

  // cOutputCtrl's flag handling for one port.
  function applyFlags(n) {
    const o = outputs[n];
    if (o.Flags & Flag.UPDATE_RESET_ROTATION_COUNT) motors[n].rotation = 0;
    if (o.Flags & Flag.UPDATE_RESET_COUNT) resetTachoLimit(n);
    if (o.Flags & Flag.UPDATE_RESET_BLOCK_COUNT) {
      motors[n].block = 0;
      model.markBlock(n);
    }
    if ((o.Flags & Flag.UPDATE_SPEED) && (o.Mode & Mode.MOTORON)) setSpeed(n, o.RunState, o.Speed, o.SyncTurnParameter);
    if (o.Flags & Flag.UPDATE_TACHO_LIMIT) setTachoLimit(n, o.TachoLimit);
    if (o.Flags & Flag.UPDATE_MODE) {
      model.setBrake(n, (o.Mode & Mode.BRAKE) !== 0);
      if (o.Mode & Mode.MOTORON) {
        if (o.Mode & Mode.REGULATED) enableRegulation(n, o.RegMode);
        else motors[n].regMode = Reg.IDLE;
      } else {
        setSpeed(n, Run.IDLE, 0, 0);
        motors[n].regMode = Reg.IDLE;
      }
    }
    if (o.Flags & Flag.UPDATE_PID_VALUES) Object.assign(motors[n], { P: o.RegPParameter, I: o.RegIParameter, D: o.RegDParameter });
    o.Flags &= Flag.PENDING_UPDATES; // a program's own flag: it clears it itself
  }

  function rampUp(n) {
    const m = motors[n];
    const sign = m.setSpeed > 0 ? 1 : -1;
    if (m.targetSpeed === 0) {
      m.targetSpeed = sign * MIN_MOVEMENT_POWER;
    } else {
      if (m.rampUpIncrement === 0) {
        m.rampUpIncrement = sign * trunc((m.goal - m.rampStart) / (m.setSpeed - m.targetSpeed));
        m.rampOld = m.count;
      }
      if (sign * m.count > sign * (m.rampOld + m.rampUpIncrement)) {
        m.targetSpeed += sign;
        m.rampOld = m.count;
        m.rampUpCount = 0;
      } else if (!(m.regMode & Reg.REGULATED) && ++m.rampUpCount > 100) {
        m.rampUpCount = 0;
        m.targetSpeed += sign;
      }
    }
    if (sign > 0 ? m.count - m.rampStart >= m.goal - m.rampStart : m.count <= m.goal) {
      m.targetSpeed = m.setSpeed;
      m.runState = Run.IDLE;
    }
    if (sign * m.targetSpeed > sign * m.setSpeed) m.targetSpeed = m.setSpeed;
    if (m.regMode === Reg.IDLE) m.actualSpeed = m.targetSpeed;
  }

  function rampDown(n) {
    const m = motors[n];
    const sign = m.targetSpeed > 0 ? 1 : -1;
    if (m.rampDownIncrement === 0) {
      const span = m.targetSpeed - m.setSpeed;
      const steps = sign * m.targetSpeed > MIN_MOVEMENT_POWER && m.setSpeed === 0 ? span - sign * MIN_MOVEMENT_POWER : span;
      m.rampDownIncrement = steps === 0 ? sign : sign * trunc((m.goal - m.count) / steps);
      m.rampOld = m.count;
    }
    if (sign * m.count > sign * (m.rampOld + m.rampDownIncrement)) {
      m.targetSpeed -= sign;
      if (sign * m.targetSpeed < MIN_MOVEMENT_POWER) m.targetSpeed = sign * MIN_MOVEMENT_POWER;
      m.rampOld = m.count;
      m.rampDownCount = 0;
      rampDownSync(n);
    } else if (!(m.regMode & Reg.REGULATED)) {
      m.rampDownCount += 1;
      if (m.rampDownCount > 30 * abs(m.rampDownIncrement)) {
        m.rampDownCount = 20 * abs(m.rampDownIncrement);
        m.targetSpeed += sign;
      }
    }
    if (isSync(m) && m.turn !== 0) {
      syncTachoLimitControl(n);
      if (m.runState === Run.IDLE) reachedTachoLimit(n);
    } else if (m.targetSpeed > 0 ? m.count >= m.goal : m.count <= m.goal) {
      reachedTachoLimit(n);
    }
    if (m.regMode === Reg.IDLE) m.actualSpeed = m.targetSpeed;
  }

  // A synchronised turn ramping down: the inner wheel running backwards slows with the outer.
  function rampDownSync(n) {
    const pair = pairOf(n);
    if (!pair) return;
    const one = motors[pair[0]];
    const two = motors[pair[1]];
    if (one.turn === 0) return;
    if (one.targetSpeed >= 0 && two.actualSpeed < 0) two.targetSpeed -= 1;
    else if (one.targetSpeed < 0 && two.actualSpeed > 0) two.targetSpeed += 1;
  }

  function stopMotor(m) {
    Object.assign(m, { setSpeed: 0, targetSpeed: 0, actualSpeed: 0, runState: Run.IDLE, regMode: Reg.IDLE });
  }

  function reachedTachoLimit(n) {
    const m = motors[n];
    if (isSync(m)) {
      const pair = pairOf(n);
      for (const p of pair || [n]) stopMotor(motors[p]);
      return;
    }
    if (m.setSpeed === 0) Object.assign(m, { targetSpeed: 0, actualSpeed: 0 });
    m.runState = Run.IDLE;
    m.regMode = Reg.IDLE;
  }

  function finishSync(one, two, from, to) {
    one.runState = Run.IDLE;
    two.runState = Run.IDLE;
    to.count = from.count; // the firmware copies count and goal across: TachoCount is then equal on both
    to.goal = from.goal;
  }

  function syncTachoLimitControl(n) {
    const pair = pairOf(n);
    if (!pair) return;
    const one = motors[pair[0]];
    const two = motors[pair[1]];
    if (one.turn > 0) {
      if (two.targetSpeed >= 0 ? two.count >= two.goal : false) finishSync(one, two, two, one);
      else if (two.targetSpeed < 0 && one.count <= one.goal) finishSync(one, two, one, two);
    } else if (one.turn < 0) {
      if (one.targetSpeed >= 0 ? one.count >= one.goal : false) finishSync(one, two, one, two);
      else if (one.targetSpeed < 0 && two.count <= two.goal) finishSync(one, two, two, one);
    } else if (one.setSpeed > 0 ? one.count >= one.goal || two.count >= two.goal
      : one.setSpeed < 0 && (one.count <= one.goal || two.count <= two.goal)) {
      one.runState = Run.IDLE;
      two.runState = Run.IDLE;
    }
  }

  function tachoLimitControl(n) {
    const m = motors[n];
    if (!m.runForever) {
      if (isSync(m)) syncTachoLimitControl(n);
      else if (m.setSpeed > 0 ? m.count >= m.goal : m.setSpeed < 0 && m.count <= m.goal) {
        m.runState = Run.IDLE;
        m.regMode = Reg.IDLE;
      }
    } else {
      if (m.count > MAX_COUNT_TO_RUN) m.count = 0;
      if (m.targetSpeed !== 0) m.goal = m.count; // running forever: the goal follows the position
    }
    if (m.regMode === Reg.IDLE) m.actualSpeed = m.targetSpeed;
  }

  // Coast, and every speed one step nearer 0 per ms: the wheel is still driven, less each ms.
  function idleControl(n) {
    const m = motors[n];
    model.setBrake(n, false);
    m.actualSpeed = towardsZero(m.actualSpeed);
    m.targetSpeed = towardsZero(m.targetSpeed);
    m.setSpeed = towardsZero(m.setSpeed);
  }

  function regulateSpeed(m) {
    const wanted = trunc((m.targetSpeed * 100) / 100);
    let error = m.oldPositionError - m.delta + wanted;
    const bound = m.P !== 0 ? trunc(32000 / m.P) : 32000;
    error = clamp(error, -bound, bound);
    const pValue = clamp(error * trunc(m.P / REG_CONST_DIV), -100, 100);
    const dValue = (error - m.oldPositionError) * trunc(m.D / REG_CONST_DIV);
    m.oldPositionError = error;
    m.accError = clamp(trunc((m.accError * 3 + error) / 4), -800, 800);
    const iValue = clamp(m.accError * trunc(m.I / REG_CONST_DIV), -100, 100);
    let total = trunc((pValue + iValue + dValue) / 2);
    if (total > 100 || total < -100) {
      total = clamp(total, -100, 100);
      m.overloaded = 1;
    }
    m.actualSpeed = total;
  }

  function regulateSync(oneN, twoN) {
    const one = motors[oneN];
    const two = motors[twoN];
    sync.dif = one.block - two.block;
    let turn = 0;
    if (one.turn !== 0) {
      if (one.block !== 0 || two.block !== 0) {
        if (one.targetSpeed >= 0) turn = one.turn > 0 ? trunc((two.turn * two.targetSpeed) / 100) : trunc((one.turn * one.targetSpeed) / 100);
        else turn = one.turn > 0 ? trunc((one.turn * -one.targetSpeed) / 100) : trunc((two.turn * -two.targetSpeed) / 100);
      } else {
        turn = one.turn;
      }
    }
    sync.turn += trunc((turn * 100) / 100) * 2;
    sync.dif = clamp(sync.dif + sync.turn, -500, 500);
    const pValue = sync.dif * trunc(one.P / REG_CONST_DIV);
    const dValue = (sync.dif - sync.oldError) * trunc(one.D / REG_CONST_DIV);
    sync.oldError = sync.dif;
    sync.accError = clamp(sync.accError + sync.dif, -900, 900);
    const iValue = sync.accError * trunc(one.I / REG_CONST_DIV);
    const correction = trunc((pValue + iValue + dValue) / 4);
    const bounded = (m, speed) => {
      let s = clamp(speed, -100, 100);
      if (one.turn !== 0) s = clamp(s, -abs(m.targetSpeed), abs(m.targetSpeed));
      return s;
    };
    one.actualSpeed = bounded(one, one.targetSpeed - correction);
    two.actualSpeed = bounded(two, two.targetSpeed + correction);
  }

  function regulate(n) {
    const m = motors[n];
    if (m.regMode & Reg.REGULATED) regulateSpeed(m);
    else if ((m.regMode & Reg.SYNC) && n < 2) {
      const pair = pairOf(n);
      if (pair && pair[0] === n) regulateSync(n, pair[1]);
    }
  }

  // dOutputCtrl: the encoder counts of the last ms, then each motor's state machine. (Every ms of
  // motion runs this: plain loops, nothing allocated.)
  const drives = motors.map(() => ({ pwm: 0 }));
  function controlMotors() {
    for (let n = 0; n < PORTS; n++) {
      drives[n].pwm = motors[n].actualSpeed;
      if (options.ideal) idealIntent(n, drives[n]);
    }
    const counts = model.step(drives);
    for (let n = 0; n < PORTS; n++) {
      const m = motors[n];
      m.delta += counts[n];
      m.count += counts[n];
      m.block += counts[n];
      m.rotation += counts[n];
      m.regTime += 1;
      if (m.runState === Run.RAMPUP) rampUp(n);
      if (m.runState === Run.RAMPDOWN) rampDown(n);
      if (m.runState === Run.RUNNING) tachoLimitControl(n);
      if (m.runState === Run.IDLE) idleControl(n);
      if (m.runState === Run.HOLD) {
        Object.assign(m, { setSpeed: 0, actualSpeed: 0, targetSpeed: 0, regTime: 0, delta: 0, runState: Run.RUNNING });
      }
      if (m.regTime > REGULATION_TIME) {
        m.regTime = 0;
        regulate(n);
        m.delta = 0;
      }
    }
  }

  // What an ideal motor needs to turn exactly as commanded: the firmware's own target and goal.
  function idealIntent(n, d) {
    const m = motors[n];
    const moving = m.runState === Run.RUNNING || m.runState === Run.RAMPUP || m.runState === Run.RAMPDOWN;
    const pair = isSync(m) && moving ? pairOf(n) : null;
    d.moving = moving;
    d.speed = m.targetSpeed;
    d.limited = !m.runForever;
    d.goal = m.goal;
    d.count = m.count;
    d.block = m.block;
    d.turn = m.turn;
    d.pair = pair && motors[pair[0]].runState !== Run.IDLE && motors[pair[1]].runState !== Run.IDLE ? pair : null;
  }

  function updateIoMap() {
    for (let n = 0; n < PORTS; n++) {
      const m = motors[n];
      const o = outputs[n];
      o.ActualSpeed = sbyte(m.actualSpeed);
      o.TachoCnt = m.count;
      o.BlockTachoCount = m.block;
      o.RotationCount = m.rotation;
      o.Overloaded = m.overloaded;
      if (!(o.Flags & Flag.PENDING_UPDATES)) o.RunState = m.runState;
    }
  }

  function tickOnce() {
    for (let n = 0; n < PORTS; n++) if (outputs[n].Flags & ~Flag.PENDING_UPDATES) applyFlags(n);
    controlMotors();
    updateIoMap();
  }

  // Nothing commanded, driven, regulated or turning: most of the brick's ms between moves. Such a
  // ms changes nothing but the regulation timer, so it is skipped. (An ideal motor at rest ignores
  // what a finished pair's regulation still hands it, so there a synchronised pair may rest too.)
  function still() {
    for (let n = 0; n < PORTS; n++) {
      const m = motors[n];
      if ((outputs[n].Flags & ~Flag.PENDING_UPDATES) !== 0 || m.actualSpeed !== 0 || m.runState !== Run.IDLE ||
        !(m.regMode === Reg.IDLE || options.ideal) || m.targetSpeed !== 0 || m.setSpeed !== 0) return false;
    }
    return model.still();
  }

  /** Runs `ms` firmware milliseconds. */
  function tick(ms = 1) {
    for (let i = 0; i < ms; i++) {
      if (still()) skip(1);
      else tickOnce();
    }
  }

  function skip(ms) {
    for (let n = 0; n < PORTS; n++) motors[n].regTime = min(motors[n].regTime + ms, REGULATION_TIME);
  }

  /** The IOMap as bytes (c_output.iom layout). */
  function ioMap() {
    const map = new Uint8Array(IOMAP_BYTES);
    const view = new DataView(map.buffer);
    outputs.forEach((o, n) => {
      const at = 32 * n;
      view.setInt32(at, o.TachoCnt, true);
      view.setInt32(at + 4, o.BlockTachoCount, true);
      view.setInt32(at + 8, o.RotationCount, true);
      view.setUint32(at + 12, o.TachoLimit >>> 0, true);
      view.setInt16(at + 16, o.MotorRPM, true);
      map[at + 18] = o.Flags;
      map[at + 19] = o.Mode;
      view.setInt8(at + 20, sbyte(o.Speed));
      view.setInt8(at + 21, o.ActualSpeed);
      map[at + 22] = o.RegPParameter;
      map[at + 23] = o.RegIParameter;
      map[at + 24] = o.RegDParameter;
      map[at + 25] = o.RunState;
      map[at + 26] = o.RegMode;
      map[at + 27] = o.Overloaded;
      view.setInt8(at + 28, sbyte(o.SyncTurnParameter));
    });
    map[96] = pwnFreq;
    return map;
  }

  /** IOMAPWRITE: the writable bytes land in their fields (the read-only counters are overwritten next ms). */
  function writeIoMap(offset, data) {
    const map = ioMap();
    map.set(data.subarray(0, max(0, IOMAP_BYTES - offset)), offset);
    const view = new DataView(map.buffer);
    outputs.forEach((o, n) => {
      const at = 32 * n;
      Object.assign(o, {
        TachoLimit: view.getUint32(at + 12, true), Flags: map[at + 18], Mode: map[at + 19], Speed: view.getInt8(at + 20),
        RegPParameter: map[at + 22], RegIParameter: map[at + 23], RegDParameter: map[at + 24], RunState: map[at + 25],
        RegMode: map[at + 26], SyncTurnParameter: view.getInt8(at + 28),
      });
    });
    pwnFreq = map[96];
  }

  /** SETOUTPUTSTATE as c_cmd stores it: the fields, then UPDATE_MODE|SPEED|TACHO_LIMIT. */
  function setOutputState(n, { power, mode, regulationMode, turnRatio, runState, tachoLimit }) {
    Object.assign(outputs[n], { Speed: power, Mode: mode, RegMode: regulationMode, SyncTurnParameter: turnRatio, RunState: runState, TachoLimit: tachoLimit });
    outputs[n].Flags |= Flag.UPDATE_MODE | Flag.UPDATE_SPEED | Flag.UPDATE_TACHO_LIMIT;
  }

  /** Program start/stop (cCmdResetDevices): coast and reset every counter and the goal. */
  function resetDevices() {
    outputs.forEach((o) => {
      Object.assign(o, { Mode: 0, RegMode: Reg.IDLE, RunState: Run.IDLE, Speed: 0, TachoLimit: 0, SyncTurnParameter: 0 });
      o.Flags = Flag.UPDATE_MODE | Flag.UPDATE_SPEED | Flag.UPDATE_TACHO_LIMIT | Flag.UPDATE_RESET_COUNT |
        Flag.UPDATE_RESET_BLOCK_COUNT | Flag.UPDATE_RESET_ROTATION_COUNT;
    });
  }

  return {
    outputs, tick, ioMap, writeIoMap, setOutputState, resetDevices,
    /** How many coming ms would change nothing but the regulation timer (a virtual clock skips them). */
    quietFor: () => (still() ? QUIET_FOREVER : 0),
    /** `ms` quiet ms at once. */
    skip,
    /** GETOUTPUTSTATE's fields: the commanded IOMap values and the counters (§2). */
    state(n) {
      const o = outputs[n];
      return {
        port: n, power: sbyte(o.Speed), mode: o.Mode, regulationMode: o.RegMode, turnRatio: sbyte(o.SyncTurnParameter),
        runState: o.RunState, tachoLimit: o.TachoLimit >>> 0, tachoCount: o.TachoCnt, blockTachoCount: o.BlockTachoCount,
        rotationCount: o.RotationCount,
      };
    },
    // What a program's IO-map writes do (vm/io-map.js): the same flags a remote command sets.
    set: (n, fields) => setOutputState(n, fields),
    resetCount(n) { outputs[n].Flags |= Flag.UPDATE_RESET_COUNT; },
    resetPosition(n, relative) { outputs[n].Flags |= relative ? Flag.UPDATE_RESET_BLOCK_COUNT : Flag.UPDATE_RESET_ROTATION_COUNT; },
    /** Whether the firmware runs the motor (its run state is not IDLE). */
    isRunning: (n) => motors[n].runState !== Run.IDLE,
    /** ActualSpeed (the PWM) as a fraction of full. */
    speedOf: (n) => outputs[n].ActualSpeed / 100,
    /** The motor's continuous shaft angle in degrees (the digital twin sees motion by it). */
    positionOf: (n) => model.angleOf(n),
    /** The motor's encoder count in whole degrees (the digital twin moves the body by it). */
    countOf: (n) => model.countOf(n),
    /** A load (a wall the twin's body pushes) stalls the wheel while it is driven `direction` (±1). */
    hold: (n, direction) => model.hold(n, direction),
    /** The controller's internal goal (MotorTachoCountToRun), for tests of the goal semantics. */
    goalOf: (n) => motors[n].goal,
  };
}

module.exports = { createOutput, PORTS, IOMAP_BYTES, Flag, Run, Reg, DEFAULT_PID };
