'use strict';
// The emulated NXT's VM on its own: what it refuses and how a program is stopped. (That it runs
// nbc's programs as the simulator does is tests/nxt/on-brick.test.js.)
const fs = require('fs');
const path = require('path');
const { readRxe } = require('../../nxt-bridge/emulator/vm/rxe-reader');
const { createVirtualBrick } = require('./support/virtual-brick');
const { uploadFile, runOnBrick, readWhole } = require('../../nxt-bridge/on-brick');

const IDLE = fs.readFileSync(path.join(__dirname, 'fixtures/idle.rxe')); // task main() { while (true) Wait(1000); }

function withFirstWord(bytes, word) {
  const patched = Buffer.from(bytes);
  const codeAt = patched.length - 2 * readRxe(bytes).code.length;
  patched.writeUInt16LE(word, codeAt);
  return patched;
}

describe('the executable file', () => {
  test('nbc\'s file reads as the firmware reads it: header counts, clumps, code', () => {
    const p = readRxe(IDLE);
    expect(p.version).toEqual({ major: 0, minor: 6 });
    expect(p.clumps.map((c) => c.fireCount)).toEqual([0, 1]); // main runs first, the subroutine when called
    expect(p.code.length).toBe(30);
  });
  test('a damaged file is refused with what is wrong', () => {
    expect(() => readRxe(IDLE.subarray(0, 20))).toThrow(/shorter than the header/);
    expect(() => readRxe(Buffer.concat([IDLE, Buffer.from([0, 0])]))).toThrow(/the file is \d+ bytes but its header describes \d+/);
    const wrongFormat = Buffer.from(IDLE);
    wrongFormat.write('Mindstorms', 0);
    wrongFormat[10] = 0x41;
    expect(() => readRxe(wrongFormat)).toThrow(/does not start with "MindstormsNXT"/);
  });
});

describe('running on the emulated brick', () => {
  test('arithmetic, arrays and strings compute as the firmware\'s C does (fixtures/arith.nxc)', async () => {
    const brick = createVirtualBrick({ arena: 'maze1' });
    await uploadFile(brick.link, 'arith.rxe', fs.readFileSync(path.join(__dirname, 'fixtures/arith.rxe')));
    await brick.link.call('startProgram', { fileName: 'arith.rxe' });
    await brick.sleep(200);
    expect(brick.firmware.lastRun).toMatchObject({ status: 'done' }); // every clump finished
    const text = new TextDecoder().decode(await readWhole(brick.link, 'vmtest.txt'));
    expect(text.split(' ')).toEqual([
      '-3', '-1', '7', '-5', // -7 / 2 and -7 % 2 truncate toward zero; negation; xor
      '0', '1', '7', '-2', // an unsigned int wraps; 4000000000 > 1 compares unsigned; abs; a float stored into a long truncates
      '7.5', '4', '0.31', // NUMTOSTRING of floats: "%.2f" without trailing zeros; sqrt
      '193', '293', 'ell', '-17', '2', // REPLACE, ARRSUBSET (length then elements), STRSUBSET, mixed arithmetic
    ]);
  });

  test('an opcode the VM does not run ends the program with its name, clump and code word', async () => {
    const brick = createVirtualBrick({ arena: 'maze1' });
    await uploadFile(brick.link, 'bad.rxe', withFirstWord(IDLE, 0x400b)); // OP_LSL: firmware 1.29 has no shifts
    await brick.link.call('startProgram', { fileName: 'bad.rxe' });
    await brick.sleep(5);
    expect((await brick.link.request('getCurrentProgramName')).statusName).toBe('NO_ACTIVE_PROGRAM');
    expect(brick.firmware.lastRun).toMatchObject({ status: 'error', message: expect.stringMatching(/does not run OP_LSL .*clump 0, code word 0/) });
  });

  test('a program that does not end is stopped (STOPPROGRAM, motors coast) and reports no result', async () => {
    const brick = createVirtualBrick({ arena: 'maze1' });
    await uploadFile(brick.link, 'idle.rxe', IDLE);
    let polls = 0;
    const out = await runOnBrick(brick.link, 'idle.rxe', { sleep: brick.sleep, pollMs: 100, shouldStop: () => ++polls > 3 });
    expect(out).toEqual({ stopped: true });
    expect(brick.firmware.lastRun).toMatchObject({ fileName: 'idle.rxe', status: 'aborted' });
    expect(brick.firmware.now).toBeGreaterThanOrEqual(400); // it ran for the polls' brick time
  });

  test('an upload checks free flash first, and replaces an older file of the same name', async () => {
    const brick = createVirtualBrick({ arena: 'maze1' });
    await uploadFile(brick.link, 'idle.rxe', Buffer.alloc(1000, 1));
    const again = await uploadFile(brick.link, 'idle.rxe', IDLE);
    expect(again).toMatchObject({ fileName: 'idle.rxe', bytes: IDLE.length });
    await expect(uploadFile(brick.link, 'huge.rxe', Buffer.alloc(200000))).rejects.toThrow(/needs 200000 bytes of flash, the brick has \d+ free/);
    await expect(uploadFile(brick.link, 'a-very-long-program-name.rxe', IDLE)).rejects.toThrow(/not a brick file name/);
  });
});
