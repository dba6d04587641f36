'use strict';
// Issue 15, point 1 (robot part): a robot.connect that fails leaves nothing running. A bad
// profile is refused before any link opens (before an emulated brick starts); a brick that
// fails during start-up has its link closed before the error is answered.
const { createRobotService } = require('../../app/host/robot-service');
const { getArena } = require('../../sim/arenas');

const maze1 = JSON.stringify(getArena('maze1'));

function failingBrick() {
  const link = {
    closed: [],
    on: () => {},
    call: async () => { throw Object.assign(new Error('the brick answered status 0xBE'), { code: 'nxt-status' }); },
    request: async () => { throw new Error('the brick answered status 0xBE'); },
    send: async () => {},
    sendBurst: async () => {},
    close: async (why) => { link.closed.push(why); },
  };
  return link;
}

test('a bad profile is refused before a link opens, emulated or not', async () => {
  const opened = [];
  const service = createRobotService({ connectBrick: async (target) => { opened.push(target); return { link: failingBrick(), path: '/dev/ttyX' }; } });
  const profile = JSON.stringify({ ports: { leftMotor: 'Z' } });
  await expect(service.connect({ emulate: true, arena: maze1, profile })).rejects.toMatchObject({
    code: 'bad-profile', message: 'robot.connect: the robot profile is not valid: ports.leftMotor: expected one of A, B, C, got "Z"',
  });
  await expect(service.connect({ port: '/dev/ttyX', profile })).rejects.toMatchObject({ code: 'bad-profile' });
  expect(opened).toEqual([]);
  expect(await service.status()).toEqual({ connected: false });
});

test('a brick that fails during start-up: its link is closed, no session is left', async () => {
  const link = failingBrick();
  const service = createRobotService({ connectBrick: async () => ({ link, path: '/dev/ttyX' }) });
  const events = [];
  service.attach((event) => events.push(event));
  await expect(service.connect({ port: '/dev/ttyX' })).rejects.toMatchObject({
    code: 'start-failed', message: expect.stringContaining('connected to /dev/ttyX, but the NXT did not answer as expected'),
  });
  expect(link.closed).toEqual(['start failed']);
  expect(await service.status()).toEqual({ connected: false });
  expect(events).not.toContain('robot.connected');
});
