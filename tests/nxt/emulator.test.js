'use strict';
// Conformance of the emulated firmware with the spec's emulator checklist (§9), on a simulated clock.
const { createHarness } = require('./support/brick-harness');
const { frame } = require('../../nxt-bridge/framing');
const { bytes, hex } = require('./support/hex');
const { SensorType, SensorMode, ModuleId, Status } = require('../../nxt-bridge/constants');
const IDLE_RXE = require('fs').readFileSync(require('path').join(__dirname, 'fixtures/idle.rxe')); // runs until stopped

const motorB = (power, limit, extra = {}) => ({
  port: 1, power, mode: 5, regulationMode: 1, turnRatio: 0, runState: 0x20, tachoLimit: limit, ...extra,
});

function source(overrides = {}) {
  return { touch: () => false, colourRgb: () => ({ r: 0, g: 0, b: 0 }), distanceCm: () => 42, goalMarker: () => false, ...overrides };
}

describe('reply rules (§9.2–9.4)', () => {
  test('GETBATTERYLEVEL answers the spec vector', () => {
    const h = createHarness();
    expect(hex(frame(h.raw(bytes('00 0B'))))).toBe('05 00 02 0B 00 78 1E');
  });
  test('reply-less commands execute silently; replies and unknown types are ignored', () => {
    const h = createHarness();
    expect(h.raw(bytes('80 03 B8 01 C8 00'))).toBeNull();
    expect(h.fw.sounds).toEqual([{ at: 1, frequencyHz: 440, durationMs: 200 }]);
    expect(h.raw(bytes('02 0B 00 78 1E'))).toBeNull();
    expect(h.raw(bytes('03 0B'))).toBeNull();
    expect(h.raw(bytes('7F 0B'))).toBeNull();
  });
  test('unknown opcodes: direct → BE, system → 8A; GETBUTTONSTATE is unimplemented', () => {
    const h = createHarness();
    expect(hex(h.raw(bytes('00 12')))).toBe('02 12 BE');
    expect(hex(h.raw(bytes('00 55')))).toBe('02 55 BE');
    expect(hex(h.raw(bytes('01 F0')))).toBe('02 F0 8A');
  });
  test('bad ports answer C0 padded to the fixed reply length', () => {
    const h = createHarness();
    expect(hex(h.raw(bytes('00 06 05')))).toBe('02 06 C0' + ' 00'.repeat(22));
    expect(hex(h.raw(bytes('00 07 09')))).toBe('02 07 C0' + ' 00'.repeat(13));
    expect(h.call('setOutputState', { port: 3 }).statusName).toBe('ILLEGAL_VALUE');
  });
  test('truncated requests get a deterministic error, never a crash', () => {
    const h = createHarness();
    expect(hex(h.raw(bytes('00 06')))).toBe('02 06 BF');
    expect(hex(h.raw(bytes('01 81 41 42')))).toBe('02 81 8A');
    expect(h.raw(bytes('80 04 01'))).toBeNull();
    expect(h.raw(bytes('00'))).toBeNull();
  });
  test('at most one telegram per 1 ms tick', () => {
    const h = createHarness();
    for (let i = 0; i < 3; i++) h.fw.receive(bytes('00 0B'));
    h.fw.tick();
    expect(h.replies).toHaveLength(1);
    expect(h.fw.queued).toBe(2);
    h.fw.advance(2);
    expect(h.replies).toHaveLength(3);
  });
  test('firmware version, device info with a settable name, keep-alive', () => {
    const h = createHarness({ name: 'NXT' });
    expect(hex(frame(h.raw(bytes('01 88'))))).toBe('07 00 02 88 00 7C 01 1D 01');
    expect(hex(frame(h.raw(bytes('00 0D'))))).toBe('07 00 02 0D 00 C0 27 09 00');
    expect(h.call('setBrickName', { name: 'ROVER' }).ok).toBe(true);
    const info = h.call('getDeviceInfo');
    expect(info.values.name).toBe('ROVER');
    expect(Array.from(info.values.address)).toEqual([0, 0x16, 0x53, 0x0a, 0x0b, 0x0c, 0]);
    expect(info.values.freeFlash).toBe(122112);
  });
  test('without KEEPALIVE the brick falls asleep after its sleep timeout', () => {
    const h = createHarness({ sleepTimeoutMs: 50 });
    h.fw.advance(30);
    h.call('keepAlive');
    h.fw.advance(40);
    expect(h.call('getBatteryLevel').ok).toBe(true);
    h.fw.advance(60);
    expect(h.call('getBatteryLevel')).toBeNull();
    expect(h.fw.asleep).toBe(true);
  });
});

describe('motors (§2.1, §7.3)', () => {
  test('a regulated limited move: effect on the next tick, ≈ power °/100 ms, echoes commanded fields', () => {
    const h = createHarness();
    h.call('setOutputState', motorB(75, 360), { reply: false });
    // Comm runs before Output in the firmware's ms: the command moves the wheel in its own ms (¾°:
    // the encoder has not counted a whole degree yet).
    expect(h.fw.output.state(1).tachoCount).toBe(0);
    h.fw.advance(99); // the GETOUTPUTSTATE's own tick makes 100 ms of motion
    expect(h.call('getOutputState', { port: 1 }).values.tachoCount).toBe(75);
    h.fw.advance(400);
    expect(h.call('getOutputState', { port: 1 }).values).toEqual({
      port: 1, power: 75, mode: 5, regulationMode: 1, turnRatio: 0, runState: 0, tachoLimit: 360,
      tachoCount: 360, blockTachoCount: 360, rotationCount: 360,
    });
  });
  test('tacho goals are cumulative: a realistic wheel runs on past its goal, and the next move is counted from the old goal', () => {
    const h = createHarness({ idealMotors: false });
    h.call('setOutputState', motorB(50, 360), { reply: false });
    h.fw.advance(1500);
    const first = h.call('getOutputState', { port: 1 }).values.tachoCount;
    expect(first).toBeGreaterThanOrEqual(370); // coasting, the PWM ramps down by 1 per ms: the wheel runs on
    h.call('setOutputState', motorB(50, 360), { reply: false });
    h.fw.advance(1500);
    // Stops at 720 (+ its own run-on), not at first + 360.
    const second = h.call('getOutputState', { port: 1 }).values.tachoCount;
    expect(second - 720).toBeLessThan(first - 360 + 1);
    expect(second).toBeGreaterThanOrEqual(720);
  });
  test('issue 9 point 1: the goal survives a coast; the back-off does not move and the next forward runs on to the old goal', () => {
    const h = createHarness();
    const drive = (power, limit) => {
      for (const port of [1, 2]) h.call('setOutputState', { port, power, mode: 5, regulationMode: 2, turnRatio: 0, runState: 0x20, tachoLimit: limit }, { reply: false });
    };
    drive(75, 4092);
    h.fw.advance(500); // a bump: the client coasts long before the limit
    h.call('setOutputState', { port: 0xff, power: 0, mode: 0, regulationMode: 0, turnRatio: 0, runState: 0, tachoLimit: 0 }, { reply: false });
    h.fw.advance(100);
    const bumped = h.call('getOutputState', { port: 1 }).values.rotationCount;
    expect(bumped).toBeLessThan(500);
    drive(-75, 143); // back off: the goal is 4092 − 143, far ahead, so the limit is already passed
    h.fw.advance(500);
    // It ends the ms it starts (an ideal motor turns in that ms): within a few degrees of the bump.
    expect(Math.abs(h.call('getOutputState', { port: 1 }).values.rotationCount - bumped)).toBeLessThan(4);
    drive(75, 143); // forward: runs on to the old goal, thousands of degrees
    h.fw.advance(8000);
    expect(h.call('getOutputState', { port: 1 }).values.tachoCount).toBe(4092);
    // The finished pair stays synchronised (only a coast ends that): a new move on B alone meets C
    // already at its goal and ends at once. So the bridge coasts, then UPDATERESETCOUNT: from here.
    for (const port of [1, 2]) h.call('updateResetCount', { port }, { reply: false });
    drive(-75, 143);
    h.fw.advance(1000);
    expect(Math.abs(h.call('getOutputState', { port: 1 }).values.tachoCount)).toBeLessThan(3);
    h.call('setOutputState', { port: 0xff, power: 0, mode: 0, regulationMode: 0, turnRatio: 0, runState: 0, tachoLimit: 0 }, { reply: false });
    for (const port of [1, 2]) h.call('updateResetCount', { port }, { reply: false });
    drive(-75, 143);
    h.fw.advance(1000);
    expect(h.call('getOutputState', { port: 1 }).values.tachoCount).toBe(-143);
  });
  test('a synchronised spin: B backwards, C forwards; TachoCount copied, RotationCount kept', () => {
    const h = createHarness();
    for (const port of [1, 2]) {
      h.call('resetMotorPosition', { port, relative: true }, { reply: false });
      h.call('setOutputState', { port, power: 50, mode: 5, regulationMode: 2, turnRatio: 100, runState: 0x20, tachoLimit: 200 }, { reply: false });
    }
    h.fw.advance(600);
    const b = h.call('getOutputState', { port: 1 }).values;
    const c = h.call('getOutputState', { port: 2 }).values;
    // The follower ends where its catch-up left it when the leader reached the goal.
    expect(Math.abs(b.rotationCount + 200)).toBeLessThanOrEqual(1);
    expect(c.rotationCount).toBe(200);
    expect(b.blockTachoCount).toBe(b.rotationCount);
    expect(b.tachoCount).toBe(c.tachoCount);
    expect(b.runState).toBe(0);
  });
  test('synchronised straight move with turn 50: the slower wheel stops', () => {
    const h = createHarness();
    for (const port of [1, 2]) {
      h.call('setOutputState', { port, power: 50, mode: 5, regulationMode: 2, turnRatio: 50, runState: 0x20, tachoLimit: 100 }, { reply: false });
    }
    h.fw.advance(400);
    expect(h.fw.output.state(1).rotationCount).toBe(0);
    expect(h.fw.output.state(2).rotationCount).toBe(100);
  });
  test('the three counters reset by their own commands only', () => {
    const h = createHarness();
    h.call('setOutputState', motorB(100, 100), { reply: false });
    h.fw.advance(200);
    h.call('resetMotorPosition', { port: 1, relative: true });
    expect(h.fw.output.state(1)).toMatchObject({ tachoCount: 100, blockTachoCount: 0, rotationCount: 100 });
    h.call('resetMotorPosition', { port: 1, relative: false });
    expect(h.fw.output.state(1)).toMatchObject({ tachoCount: 100, rotationCount: 0 });
    h.call('updateResetCount', { port: 1 });
    expect(h.fw.output.state(1).tachoCount).toBe(0);
  });
  test('coast on all ports stops a run-forever motor; port FF reaches all three', () => {
    const h = createHarness();
    h.call('setOutputState', motorB(-60, 0), { reply: false });
    h.fw.advance(99);
    expect(h.fw.output.state(1).rotationCount).toBe(-60);
    h.raw(bytes('80 04 FF 00 00 00 00 00 00 00 00 00')); // takes effect in its own ms
    h.fw.advance(100);
    expect(h.fw.output.state(1)).toMatchObject({ rotationCount: -60, runState: 0 });
  });
});

describe('sensors (§2.2, §2.3, §4, §5)', () => {
  test('touch: invalid for 20 ms after a type change, boolean threshold, raw 183 when pressed', () => {
    let pressed = false;
    const h = createHarness({ twin: { source: source({ touch: () => pressed }) } });
    h.call('setInputMode', { port: 0, sensorType: SensorType.SWITCH, sensorMode: SensorMode.BOOLEAN });
    expect(h.call('getInputValues', { port: 0 }).values.valid).toBe(false);
    h.fw.advance(20);
    expect(h.call('getInputValues', { port: 0 }).values).toMatchObject({ valid: true, raw: 1023, scaled: 0 });
    pressed = true;
    expect(h.call('getInputValues', { port: 0 }).values).toMatchObject({ raw: 183, normalized: 183, scaled: 1 });
    h.call('setInputMode', { port: 0, sensorType: SensorType.SWITCH, sensorMode: SensorMode.RAW });
    expect(h.call('getInputValues', { port: 0 }).values).toMatchObject({ valid: true, scaled: 183 });
  });
  test('COLORFULL: 400 ms to become valid, colour number in scaled, raw untouched, RGB in the IOMap', () => {
    const h = createHarness({ twin: { source: source({ colourRgb: () => ({ r: 237, g: 237, b: 49 }) }) } });
    h.call('setInputMode', { port: 2, sensorType: SensorType.COLOR_FULL, sensorMode: 0 });
    h.fw.advance(300);
    expect(h.call('getInputValues', { port: 2 }).values.valid).toBe(false);
    h.fw.advance(100);
    expect(h.call('getInputValues', { port: 2 }).values).toMatchObject({ valid: true, scaled: 4, raw: 0, normalized: 0 });
    const map = h.call('ioMapRead', { moduleId: ModuleId.INPUT, offset: 80 + 84 * 2 + 52, count: 29 }).values.data;
    const view = new DataView(map.buffer);
    expect([view.getUint16(8, true), view.getUint16(10, true), view.getUint16(12, true)]).toEqual([951, 951, 197]);
    expect(map[28]).toBe(0);
    // A colour type on a port with no colour sensor never becomes valid.
    h.call('setInputMode', { port: 1, sensorType: SensorType.COLOR_FULL, sensorMode: 0 });
    h.fw.advance(1000);
    expect(h.call('getInputValues', { port: 1 }).values.valid).toBe(false);
  });
  test('ultrasonic over I²C: the spec sequence, pending status, identification, errors', () => {
    const h = createHarness({ twin: { source: source({ distanceCm: () => 42 }) } });
    const lsWrite = (tx, rx) => h.call('lsWrite', { port: 3, txData: tx, rxLength: rx });
    h.call('setInputMode', { port: 3, sensorType: SensorType.LOWSPEED_9V, sensorMode: 0 });
    expect(lsWrite([2, 0x42], 1).statusName).toBe('COMM_CHANNEL_NOT_READY');
    h.fw.advance(100);
    expect(lsWrite([2, 0x41, 2], 0).ok).toBe(true);
    h.fw.advance(10);
    expect(lsWrite([2, 0x42], 1).ok).toBe(true);
    expect(h.call('lsGetStatus', { port: 3 }).statusName).toBe('PENDING_COMMUNICATION');
    expect(h.call('lsRead', { port: 3 }).status).toBe(Status.PENDING_COMMUNICATION);
    h.fw.advance(5);
    expect(h.call('lsGetStatus', { port: 3 }).values.bytesReady).toBe(1);
    expect(hex(frame(h.raw(bytes('00 10 03'))))).toBe('14 00 02 10 00 01 2A' + ' 00'.repeat(15));
    lsWrite([2, 0x10], 8);
    h.fw.advance(20);
    expect(new TextDecoder().decode(h.call('lsRead', { port: 3 }).values.data).replace(/\0+$/, '')).toBe('Sonar');
    expect(lsWrite(new Array(17).fill(0), 0).statusName).toBe('ILLEGAL_SIZE');
    lsWrite([4, 0x42], 1); // nobody answers at address 4
    h.fw.advance(20);
    expect(h.call('lsGetStatus', { port: 3 }).statusName).toBe('BUS_ERROR');
    expect(h.call('lsWrite', { port: 0, txData: [2, 0x42], rxLength: 1 }).statusName).toBe('COMM_CHANNEL_NOT_READY');
  });
  test('continuous mode refreshes the distance about every 50 ms', () => {
    let cm = 30;
    const h = createHarness({ twin: { source: source({ distanceCm: () => cm }) } });
    h.call('setInputMode', { port: 3, sensorType: SensorType.LOWSPEED_9V, sensorMode: 0 });
    h.fw.advance(60);
    const read = () => {
      h.call('lsWrite', { port: 3, txData: [2, 0x42], rxLength: 1 });
      h.fw.advance(6);
      return h.call('lsRead', { port: 3 }).values.data[0];
    };
    expect(read()).toBe(30);
    cm = 80;
    expect(read()).toBe(30); // the last ping is younger than 50 ms
    h.fw.advance(50);
    expect(read()).toBe(80);
  });
});

describe('programs, mailboxes and files (§2, §3, §9.8)', () => {
  test('an upload as nxt-push does it, then FIND, READ and STARTPROGRAM', () => {
    const h = createHarness();
    expect(hex(frame(h.raw(bytes('01 85 68 65 6C 6C 6F 2E 72 78 65' + ' 00'.repeat(11))))))
      .toBe('17 00 02 85 87 68 65 6C 6C 6F 2E 72 78 65' + ' 00'.repeat(11));
    const content = Uint8Array.from({ length: 200 }, (_, i) => i);
    const { handle } = h.call('openWrite', { fileName: 'hello.rxe', fileSize: 200 }).values;
    expect(h.call('write', { handle, data: content.subarray(0, 118) }).values.count).toBe(118);
    expect(h.call('write', { handle, data: content.subarray(118) }).values.count).toBe(82);
    expect(h.call('close', { handle }).ok).toBe(true);
    const found = h.call('findFirst', { pattern: '*.rxe' });
    expect(found.values).toMatchObject({ fileName: 'hello.rxe', fileSize: 200 });
    expect(h.call('findNext', { handle: found.values.handle }).statusName).toBe('FILE_NOT_FOUND');
    const r = h.call('openRead', { fileName: 'hello.rxe' }).values;
    expect(r.fileSize).toBe(200);
    expect(Array.from(h.call('read', { handle: r.handle, count: 5 }).values.data)).toEqual([0, 1, 2, 3, 4]);
    expect(h.call('getDeviceInfo').values.freeFlash).toBe(122112 - 200);
    expect(h.call('startProgram', { fileName: 'missing.rxe' }).statusName).toBe('ILLEGAL_VALUE');
    // The firmware accepts any existing file, then fails to activate one that is no executable.
    expect(h.call('startProgram', { fileName: 'hello.rxe' }).ok).toBe(true);
    expect(h.call('getCurrentProgramName').statusName).toBe('NO_ACTIVE_PROGRAM');
    expect(h.fw.lastRun).toMatchObject({ fileName: 'hello.rxe', status: 'error', message: expect.stringMatching(/not an NXT executable/) });
  });
  test('a file written past its declared size is discarded at CLOSE', () => {
    const h = createHarness();
    const { handle } = h.call('openWrite', { fileName: 'a.txt', fileSize: 2 }).values;
    expect(h.call('write', { handle, data: [1, 2, 3] }).statusName).toBe('EOF_EXPECTED');
    h.call('close', { handle });
    expect(h.call('findFirst', { pattern: 'a.txt' }).statusName).toBe('FILE_NOT_FOUND');
  });
  test('mailboxes: only while a program runs, NUL-terminated, 5 deep, empty → 0x40', () => {
    const h = createHarness();
    expect(hex(h.raw(bytes('00 01')))).toBe('02 01 EC');
    expect(h.call('messageWrite', { inbox: 0, message: 'x' }).statusName).toBe('NO_ACTIVE_PROGRAM');
    h.fw.storeFile('run.rxe', IDLE_RXE);
    h.call('startProgram', { fileName: 'run.rxe' });
    expect(h.raw(bytes('00 09 00 02 68 69')).at(-1)).toBe(Status.ILLEGAL_VALUE); // no terminating NUL
    expect(h.call('messageWrite', { inbox: 20, message: 'x' }).statusName).toBe('ILLEGAL_MAILBOX');
    h.call('messageWrite', { inbox: 10, message: 'hi' });
    expect(hex(frame(h.raw(bytes('00 13 0A 00 01'))))).toBe('40 00 02 13 00 00 03 68 69' + ' 00'.repeat(57));
    expect(h.call('messageRead', { remoteInbox: 10, localInbox: 0, remove: true }).statusName).toBe('MAILBOX_EMPTY');
    for (let i = 1; i <= 6; i++) h.call('messageWrite', { inbox: 3, message: String(i) });
    expect(Array.from(h.call('messageRead', { remoteInbox: 3, localInbox: 3, remove: true }).values.data)).toEqual([0x32, 0]);
  });
  test('program start resets motors, counters and sensor types (§7.5)', () => {
    const h = createHarness();
    h.fw.storeFile('run.rxe', IDLE_RXE);
    h.call('setOutputState', motorB(100, 0), { reply: false });
    h.call('setInputMode', { port: 0, sensorType: SensorType.SWITCH, sensorMode: 0 });
    h.fw.advance(50);
    h.call('startProgram', { fileName: 'run.rxe' });
    h.fw.advance(5);
    expect(h.fw.output.state(1)).toMatchObject({ rotationCount: 0, tachoCount: 0, power: 0 });
    expect(h.call('getInputValues', { port: 0 }).values.sensorType).toBe(SensorType.NO_SENSOR);
  });
  test('IOMAPREAD of the Output module: both wheels from the same millisecond', () => {
    const h = createHarness();
    h.call('setOutputState', motorB(50, 0), { reply: false });
    h.fw.advance(99);
    const data = h.call('ioMapRead', { moduleId: ModuleId.OUTPUT, offset: 32, count: 32 }).values.data;
    const view = new DataView(data.buffer);
    expect(view.getInt32(8, true)).toBe(50);
    expect(view.getInt8(20)).toBe(50); // Speed as commanded; ActualSpeed (21) is the PWM the regulator sets
    expect(data[25]).toBe(0x20);
    expect(h.call('ioMapRead', { moduleId: ModuleId.OUTPUT, offset: 95, count: 10 }).statusName).toBe('OUT_OF_BOUNDARY');
    expect(h.call('ioMapRead', { moduleId: ModuleId.UI, offset: 0, count: 1 }).statusName).toBe('MODULE_NOT_FOUND');
  });
});
