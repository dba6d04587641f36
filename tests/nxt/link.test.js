'use strict';
// The link: reply matching, timeouts, garbage, closing, pacing and bursts, against a hand-played brick.
const { createLink } = require('../../nxt-bridge/link');
const { NxtStatusError } = require('../../nxt-bridge/codec');
const { NxtLinkError } = require('../../nxt-bridge/errors');
const { createFakeTransport } = require('./support/fake-transport');
const { bytes, hex } = require('./support/hex');

const BATTERY_REPLY = bytes('05 00 02 0B 00 78 1E');
const KEEPALIVE_REPLY = bytes('07 00 02 0D 00 C0 27 09 00');

test('a request resolves with its decoded reply; a bad status rejects with a named error', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0 });
  fake.answer((w) => setTimeout(() => fake.inject(hex(w) === '02 00 00 0B' ? BATTERY_REPLY : bytes('03 00 02 01 EC')), 1));
  await expect(link.call('getBatteryLevel')).resolves.toEqual({ millivolts: 7800 });
  const err = await link.call('stopProgram').catch((e) => e);
  expect(err).toBeInstanceOf(NxtStatusError);
  expect(err.statusName).toBe('NO_ACTIVE_PROGRAM');
});

/** The far end answers keep-alives (and, once `battery` is set, battery requests); it ignores the rest. */
function answerKeepAlives(fake, { battery = false } = {}) {
  fake.answer((w) => setTimeout(() => {
    if (hex(w) === '02 00 00 0D') fake.inject(KEEPALIVE_REPLY);
    else if (battery && hex(w) === '02 00 00 0B') fake.inject(BATTERY_REPLY);
  }, 1));
}

test('a reply that never comes, from a brick that still answers a keep-alive, is a timeout error and the link keeps working', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 30 });
  answerKeepAlives(fake);
  const err = await link.call('getBatteryLevel').catch((e) => e);
  expect(err).toBeInstanceOf(NxtLinkError);
  expect(err).toMatchObject({ code: 'TIMEOUT', userFacing: true });
  expect(err.message).toMatch(/no reply from the NXT to getBatteryLevel within 30 ms/);
  expect(link.closed).toBeNull();
  answerKeepAlives(fake, { battery: true });
  await expect(link.call('getBatteryLevel')).resolves.toEqual({ millivolts: 7800 });
  expect(link.stats.timeouts).toBe(1);
});

test('a brick that stops answering altogether (switched off, out of range): the link closes, says why, and lets go of the port', async () => {
  const fake = createFakeTransport();
  let portClosed = 0;
  const close = fake.transport.close;
  fake.transport.close = () => { portClosed += 1; close(); };
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 30 });
  const closed = [];
  link.on('closed', (why) => closed.push(why));
  const err = await link.call('getOutputState', { port: 1 }).catch((e) => e);
  expect(err).toMatchObject({ code: 'CLOSED', userFacing: true });
  expect(err.message).toBe('the connection to the NXT is closed: the NXT stopped answering: no reply to getOutputState '
    + 'within 30 ms, nor to a keep-alive (is it switched on and in range?)');
  expect(closed).toEqual([link.closed]);
  expect(hex(fake.writes[1])).toBe('02 00 00 0D'); // the probe
  await expect(link.call('getBatteryLevel')).rejects.toMatchObject({ code: 'CLOSED' });
  await new Promise((r) => setTimeout(r, 0));
  expect(portClosed).toBe(1);
});

test('a link told not to probe (asking a port who it is) just times out, and stays open', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 30, probeSilence: false });
  await expect(link.call('getDeviceInfo')).rejects.toMatchObject({ code: 'TIMEOUT' });
  expect(fake.writes).toHaveLength(1);
  expect(link.closed).toBeNull();
});

test('a late reply to a timed-out request is discarded, not taken for the next one', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 20 });
  const garbage = [];
  link.on('garbage', (g) => garbage.push(g.reason));
  answerKeepAlives(fake); // the output-state request goes unanswered; the probe is answered
  await expect(link.call('getOutputState', { port: 1 })).rejects.toMatchObject({ code: 'TIMEOUT' });
  fake.answer(() => setTimeout(() => {
    fake.inject(bytes(`19 00 02 06 00 01 ${'00 '.repeat(21)}`)); // the output-state answer, too late
    fake.inject(BATTERY_REPLY);
  }, 1));
  await expect(link.call('getBatteryLevel')).resolves.toEqual({ millivolts: 7800 });
  expect(garbage).toEqual(['unexpected reply to opcode 0x6']);
});

test('garbage and truncated frames never crash the link; a timeout resynchronises the framing', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 30 });
  const garbage = [];
  link.on('garbage', (g) => garbage.push(g.reason));
  fake.answer((w) => setTimeout(() => {
    if (hex(w) === '02 00 00 0D') fake.inject(KEEPALIVE_REPLY);
    else fake.inject(bytes('03 00 99 98 97 04 00 02 0B')); // junk, then half a reply
  }, 1));
  await expect(link.call('getBatteryLevel')).rejects.toMatchObject({ code: 'TIMEOUT' });
  expect(garbage[0]).toMatch(/not a reply telegram/);
  fake.answer(() => setTimeout(() => fake.inject(BATTERY_REPLY), 1));
  await expect(link.call('getBatteryLevel')).resolves.toEqual({ millivolts: 7800 });
});

test('closing mid-request rejects it and every later call, and says so once', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 5000 });
  const closed = [];
  link.on('closed', (why) => closed.push(why));
  const pending = link.call('getBatteryLevel');
  await new Promise((r) => setTimeout(r, 5));
  fake.sever('/dev/rfcomm0 went away');
  await expect(pending).rejects.toMatchObject({ code: 'CLOSED', message: expect.stringMatching(/went away/) });
  await expect(link.call('getBatteryLevel')).rejects.toMatchObject({ code: 'CLOSED' });
  await expect(link.send('keepAlive')).rejects.toMatchObject({ code: 'CLOSED' });
  expect(closed).toEqual(['/dev/rfcomm0 went away']);
});

test('sends are spaced; a burst is one write of several reply-less frames', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 25 });
  const started = Date.now();
  await link.send('playTone', { frequencyHz: 440, durationMs: 200 });
  await link.send('playTone', { frequencyHz: 440, durationMs: 200 });
  expect(Date.now() - started).toBeGreaterThanOrEqual(24);
  await link.sendBurst([['resetMotorPosition', { port: 1, relative: true }], ['resetMotorPosition', { port: 2, relative: true }]]);
  expect(fake.writes).toHaveLength(3);
  expect(hex(fake.writes[0])).toBe('06 00 80 03 B8 01 C8 00');
  expect(hex(fake.writes[2])).toBe('04 00 80 0A 01 01 04 00 80 0A 02 01');
});

test('USB framing: telegrams travel without a length prefix', async () => {
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, usb: true });
  fake.answer(() => setTimeout(() => fake.inject(bytes('02 0B 00 28 23')), 1));
  await expect(link.call('getBatteryLevel')).resolves.toEqual({ millivolts: 9000 });
  expect(hex(fake.writes[0])).toBe('00 0B');
});

test('issue 15 point 8: after the brick went silent the link keeps sending its last words, so motors stop once it hears again', async () => {
  const { createVirtualClock } = require('../../nxt-bridge/clock');
  const clock = createVirtualClock();
  const fake = createFakeTransport();
  const link = createLink(fake.transport, { sendSpacingMs: 0, replyTimeoutMs: 100, clock });
  const COAST = { port: 0xff, power: 0, mode: 0, regulationMode: 0, turnRatio: 0, runState: 0, tachoLimit: 0 };
  link.setLastWords([['setOutputState', COAST]]);
  const closed = new Promise((resolve) => link.on('closed', resolve));
  const err = await link.call('getBatteryLevel').catch((e) => e); // nothing answers: no reply, no keep-alive
  expect(err).toMatchObject({ code: 'CLOSED' });
  expect(await closed).toMatch(/stopped answering/);
  const coastFrame = '0C 00 80 04 FF 00 00 00 00 00 00 00 00 00';
  await clock.sleep(1000);
  const coasts = fake.writes.filter((w) => hex(w) === coastFrame).length;
  expect(coasts).toBeGreaterThanOrEqual(3); // every 250 ms: the brick back in range hears one at once
});
