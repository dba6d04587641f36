'use strict';
// Byte-exact vectors from /work/shared/spec/nxt-vectors.txt (Bluetooth frames, prefix included).
const { encodeRequest, encodeReply, decodeReply, decodeRequest, expectOk, NxtStatusError, CodecError } =
  require('../../nxt-bridge/codec');
const { frame, createDeframer, usbTransfer } = require('../../nxt-bridge/framing');
const { Status, OutputMode, RegulationMode, RunState, SensorType, SensorMode, ModuleId } =
  require('../../nxt-bridge/constants');
const { bytes, hex } = require('./support/hex');

const req = (name, values, options) => hex(frame(encodeRequest(name, values, options)));
const rep = (name, status, values) => hex(frame(encodeReply(name, status, values)));
const dec = (text) => decodeReply(bytes(text).slice(2));

describe('request encoding matches the spec vectors', () => {
  const noReply = { reply: false };
  test.each([
    ['GETBATTERYLEVEL', () => req('getBatteryLevel'), '02 00 00 0B'],
    ['PLAYTONE 440/200', () => req('playTone', { frequencyHz: 440, durationMs: 200 }, noReply), '06 00 80 03 B8 01 C8 00'],
    ['SETOUTPUTSTATE B speed 360', () => req('setOutputState', {
      port: 1, power: 75, mode: OutputMode.MOTOR_ON | OutputMode.REGULATED, regulationMode: RegulationMode.MOTOR_SPEED,
      turnRatio: 0, runState: RunState.RUNNING, tachoLimit: 360,
    }, noReply), '0C 00 80 04 01 4B 05 01 00 20 68 01 00 00'],
    ['SETOUTPUTSTATE all coast', () => req('setOutputState', { port: 0xff }, noReply), '0C 00 80 04 FF 00 00 00 00 00 00 00 00 00'],
    ['SETOUTPUTSTATE B spin', () => req('setOutputState', {
      port: 1, power: 50, mode: 5, regulationMode: 2, turnRatio: 100, runState: 0x20, tachoLimit: 200,
    }, noReply), '0C 00 80 04 01 32 05 02 64 20 C8 00 00 00'],
    ['SETOUTPUTSTATE B reverse -60', () => req('setOutputState', {
      port: 1, power: -60, mode: 1, regulationMode: 0, turnRatio: 0, runState: 0x20, tachoLimit: 0,
    }, noReply), '0C 00 80 04 01 C4 01 00 00 20 00 00 00 00'],
    ['GETOUTPUTSTATE B', () => req('getOutputState', { port: 1 }), '03 00 00 06 01'],
    ['RESETMOTORPOSITION rel', () => req('resetMotorPosition', { port: 1, relative: true }), '04 00 00 0A 01 01'],
    ['RESETMOTORPOSITION abs', () => req('resetMotorPosition', { port: 1, relative: false }), '04 00 00 0A 01 00'],
    ['UPDATERESETCOUNT B', () => req('updateResetCount', { port: 1 }), '03 00 00 21 01'],
    ['SETINPUTMODE S1 switch', () => req('setInputMode', { port: 0, sensorType: SensorType.SWITCH, sensorMode: SensorMode.BOOLEAN }, noReply), '05 00 80 05 00 01 20'],
    ['SETINPUTMODE S3 colour', () => req('setInputMode', { port: 2, sensorType: SensorType.COLOR_FULL, sensorMode: 0 }, noReply), '05 00 80 05 02 0D 00'],
    ['SETINPUTMODE S4 LS 9V', () => req('setInputMode', { port: 3, sensorType: SensorType.LOWSPEED_9V, sensorMode: 0 }, noReply), '05 00 80 05 03 0B 00'],
    ['LSWRITE continuous', () => req('lsWrite', { port: 3, txData: [0x02, 0x41, 0x02], rxLength: 0 }), '08 00 00 0F 03 03 00 02 41 02'],
    ['LSWRITE read distance', () => req('lsWrite', { port: 3, txData: [0x02, 0x42], rxLength: 1 }), '07 00 00 0F 03 02 01 02 42'],
    ['KEEPALIVE', () => req('keepAlive'), '02 00 00 0D'],
    ['STARTPROGRAM', () => req('startProgram', { fileName: 'hello.rxe' }), '16 00 00 00 68 65 6C 6C 6F 2E 72 78 65 00 00 00 00 00 00 00 00 00 00 00'],
    ['MESSAGEWRITE hello', () => req('messageWrite', { inbox: 0, message: 'hello' }), '0A 00 00 09 00 06 68 65 6C 6C 6F 00'],
    ['MESSAGEREAD', () => req('messageRead', { remoteInbox: 10, localInbox: 0, remove: true }), '05 00 00 13 0A 00 01'],
    ['GETFIRMWAREVERSION', () => req('getFirmwareVersion'), '02 00 01 88'],
    ['GETDEVICEINFO', () => req('getDeviceInfo'), '02 00 01 9B'],
    ['SETBRICKNAME', () => req('setBrickName', { name: 'ROVER' }), '11 00 01 98 52 4F 56 45 52 00 00 00 00 00 00 00 00 00 00'],
    ['OPENWRITE', () => req('openWrite', { fileName: 'hello.rxe', fileSize: 1496 }), '1A 00 01 81 68 65 6C 6C 6F 2E 72 78 65 00 00 00 00 00 00 00 00 00 00 00 D8 05 00 00'],
    ['WRITE', () => req('write', { handle: 0, data: 'Mind' }), '07 00 01 83 00 4D 69 6E 64'],
    ['CLOSE', () => req('close', { handle: 0 }), '03 00 01 84 00'],
    ['READ', () => req('read', { handle: 1, count: 118 }), '05 00 01 82 01 76 00'],
    ['FINDFIRST', () => req('findFirst', { pattern: '*.*' }), '16 00 01 86 2A 2E 2A 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00'],
    ['IOMAPREAD colour', () => req('ioMapRead', { moduleId: ModuleId.INPUT, offset: 132, count: 29 }), '0A 00 01 94 01 00 03 00 84 00 1D 00'],
    ['IOMAPREAD speed', () => req('ioMapRead', { moduleId: ModuleId.OUTPUT, offset: 53, count: 1 }), '0A 00 01 94 01 00 02 00 35 00 01 00'],
  ])('%s', (_label, make, expected) => {
    expect(make()).toBe(expected);
  });

  test('nxt-python vector: SETOUTPUTSTATE B −100, turn −5, limit 0x04030201', () => {
    const t = encodeRequest('setOutputState', {
      port: 1, power: -100, mode: 1, regulationMode: 0, turnRatio: -5, runState: 0x20, tachoLimit: 0x04030201,
    }, { reply: false });
    expect(hex(t)).toBe('80 04 01 9C 01 00 FB 20 01 02 03 04');
  });
});

describe('reply encoding matches the spec vectors', () => {
  test.each([
    ['battery', () => rep('getBatteryLevel', 0, { millivolts: 7800 }), '05 00 02 0B 00 78 1E'],
    ['keepalive', () => rep('keepAlive', 0, { sleepTimeoutMs: 600000 }), '07 00 02 0D 00 C0 27 09 00'],
    ['no program', () => rep('stopProgram', Status.NO_ACTIVE_PROGRAM), '03 00 02 01 EC'],
    ['LS status', () => rep('lsGetStatus', 0, { bytesReady: 1 }), '04 00 02 0E 00 01'],
    ['LS pending', () => rep('lsGetStatus', Status.PENDING_COMMUNICATION), '04 00 02 0E 20 00'],
    ['LS read 42', () => rep('lsRead', 0, { bytesRead: 1, data: [42] }), '14 00 02 10 00 01 2A' + ' 00'.repeat(15)],
    ['firmware', () => rep('getFirmwareVersion', 0, { protocolMinor: 0x7c, protocolMajor: 1, firmwareMinor: 0x1d, firmwareMajor: 1 }), '07 00 02 88 00 7C 01 1D 01'],
    ['device info', () => rep('getDeviceInfo', 0, { name: 'NXT', address: [0, 0x16, 0x53, 0x0a, 0x0b, 0x0c, 0], freeFlash: 60000 }),
      '21 00 02 9B 00 4E 58 54' + ' 00'.repeat(12) + ' 00 16 53 0A 0B 0C 00 00 00 00 00 60 EA 00 00'],
    ['delete not found', () => rep('delete', Status.FILE_NOT_FOUND, { fileName: 'hello.rxe' }),
      '17 00 02 85 87 68 65 6C 6C 6F 2E 72 78 65' + ' 00'.repeat(11)],
    ['open write', () => rep('openWrite', 0, { handle: 0 }), '04 00 02 81 00 00'],
    ['write', () => rep('write', 0, { handle: 0, count: 4 }), '06 00 02 83 00 00 04 00'],
    ['close', () => rep('close', 0, { handle: 0 }), '04 00 02 84 00 00'],
    ['open read', () => rep('openRead', 0, { handle: 1, fileSize: 1496 }), '08 00 02 80 00 01 D8 05 00 00'],
    ['find first', () => rep('findFirst', 0, { handle: 0, fileName: 'hello.rxe', fileSize: 1496 }),
      '1C 00 02 86 00 00 68 65 6C 6C 6F 2E 72 78 65' + ' 00'.repeat(11) + ' D8 05 00 00'],
    ['find next none', () => rep('findNext', Status.FILE_NOT_FOUND), '1C 00 02 87 87' + ' 00'.repeat(25)],
    ['message read hi', () => rep('messageRead', 0, { localInbox: 0, size: 3, data: [0x68, 0x69, 0] }),
      '40 00 02 13 00 00 03 68 69' + ' 00'.repeat(57)],
  ])('%s', (_label, make, expected) => {
    expect(make()).toBe(expected);
  });
});

describe('reply decoding', () => {
  test('GETOUTPUTSTATE: signed counters and echoed fields', () => {
    const r = dec('19 00 02 06 00 01 4B 05 01 00 00 68 01 00 00 74 01 00 00 74 01 00 00 42 04 00 00');
    expect(r).toMatchObject({ command: 'getOutputState', ok: true });
    expect(r.values).toEqual({
      port: 1, power: 75, mode: 5, regulationMode: 1, turnRatio: 0, runState: 0, tachoLimit: 360,
      tachoCount: 372, blockTachoCount: 372, rotationCount: 1090,
    });
    const negative = encodeReply('getOutputState', 0, { port: 2, rotationCount: -1090, power: -75 });
    expect(decodeReply(negative).values).toMatchObject({ rotationCount: -1090, power: -75 });
  });

  test('GETINPUTVALUES touch and colour', () => {
    expect(dec('10 00 02 07 00 00 01 00 01 20 B7 00 B7 00 01 00 B7 00').values).toEqual({
      port: 0, valid: true, calibrated: false, sensorType: 1, sensorMode: 0x20, raw: 183, normalized: 183,
      scaled: 1, calibratedValue: 183,
    });
    expect(dec('10 00 02 07 00 02 01 00 0D 00 00 00 00 00 04 00 00 00').values.scaled).toBe(4);
  });

  test('LSREAD keeps only the bytes read; MESSAGEREAD only the message', () => {
    expect(Array.from(dec('14 00 02 10 00 01 2A' + ' 00'.repeat(15)).values.data)).toEqual([42]);
    const m = dec('40 00 02 13 00 00 03 68 69' + ' 00'.repeat(57));
    expect(Array.from(m.values.data)).toEqual([0x68, 0x69, 0]);
  });

  test('GETDEVICEINFO name, address, free flash; battery 9000 mV from nxt-python', () => {
    const info = dec('21 00 02 9B 00 4E 58 54' + ' 00'.repeat(12) + ' 00 16 53 0A 0B 0C 00 00 00 00 00 60 EA 00 00');
    expect(info.values.name).toBe('NXT');
    expect(Array.from(info.values.address)).toEqual([0, 0x16, 0x53, 0x0a, 0x0b, 0x0c, 0]);
    expect(info.values.freeFlash).toBe(60000);
    expect(decodeReply(bytes('02 0B 00 28 23')).values.millivolts).toBe(9000);
  });

  test('error statuses become named errors', () => {
    const r = dec('03 00 02 01 EC');
    expect(r).toMatchObject({ ok: false, statusName: 'NO_ACTIVE_PROGRAM', status: 0xec });
    expect(() => expectOk(r)).toThrow(NxtStatusError);
    expect(() => expectOk(r)).toThrow(/stopProgram: no program is running \(status 0xEC NO_ACTIVE_PROGRAM\)/);
    expect(dec('03 00 02 12 BE').statusName).toBe('UNKNOWN_COMMAND');
  });

  test('truncated and malformed replies are CodecErrors, not crashes', () => {
    expect(() => decodeReply(bytes('02 06 00 01 4B'))).toThrow(CodecError);
    expect(() => decodeReply(bytes('02 06'))).toThrow(/need at least/);
    expect(() => decodeReply(bytes('00 0B 00 00 00'))).toThrow(/not a reply/);
    expect(() => decodeReply(bytes('02 55 00'))).toThrow(/unknown opcode 0x55/);
  });

  test('GETPROPERTY answers a u32 sleep timeout', () => {
    const t = encodeReply('getProperty', 0, { property: 2, value: 600000 });
    expect(hex(t)).toBe('02 20 00 C0 27 09 00');
    expect(decodeReply(t).values.value).toBe(600000);
  });
});

describe('request decoding (the emulator side)', () => {
  test('round trip of every field kind', () => {
    const d = decodeRequest(bytes('00 0F 03 02 08 02 42'));
    expect(d.command.name).toBe('lsWrite');
    expect(d.values.rxLength).toBe(8);
    expect(Array.from(d.values.txData)).toEqual([2, 0x42]);
    const m = decodeRequest(bytes('00 09 00 06 68 65 6C 6C 6F 00'));
    expect(Array.from(m.values.message)).toEqual([0x68, 0x65, 0x6c, 0x6c, 0x6f, 0]);
    expect(decodeRequest(bytes('80 04 01 9C 01 00 FB 20 01 02 03 04'))).toMatchObject({
      replyWanted: false, values: { power: -100, turnRatio: -5, tachoLimit: 0x04030201 },
    });
  });
  test('unknown opcodes and types decode without a command', () => {
    expect(decodeRequest(bytes('00 12')).command).toBeDefined(); // in the table; the emulator answers 0xBE
    expect(decodeRequest(bytes('00 55')).command).toBeUndefined();
    expect(decodeRequest(bytes('03 0B')).command).toBeUndefined();
  });
  test('bad field values are named', () => {
    expect(() => encodeRequest('setBrickName', { name: 'A'.repeat(16) })).toThrow(/field name: at most 15 bytes/);
    expect(() => encodeRequest('setOutputState', { port: 'B' })).toThrow(/field port: expected an integer/);
    expect(() => encodeRequest('fly')).toThrow(/unknown NXT command 'fly'/);
  });
});

describe('framing', () => {
  test('deframer reassembles split and joined frames, skips zero-length frames', () => {
    const d = createDeframer();
    expect(d.push(bytes('05 00 02'))).toEqual([]);
    expect(d.buffered).toBe(3);
    const out = d.push(bytes('0B 00 78 1E 00 00 03 00 02 01 EC 02'));
    expect(out.map(hex)).toEqual(['02 0B 00 78 1E', '02 01 EC']);
    expect(d.buffered).toBe(1);
  });
  test('USB transfers are unframed and at most 64 bytes', () => {
    expect(hex(usbTransfer(encodeRequest('getBatteryLevel')))).toBe('00 0B');
    expect(() => usbTransfer(new Uint8Array(65))).toThrow(/at most 64/);
  });
});
