/**
 * @jest-environment node
 */
'use strict';
// The robot panel's host side against an emulated brick in this process: the same handler table
// the browser reaches over the web host's socket.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createHandlers, dispatch } = require('../../../app/host/handlers');
const { createProjectStore } = require('../../../app/host/project-store');
const { createRobotService } = require('../../../app/host/robot-service');
const { getArena } = require('../../../sim/arenas');
const { runEpisode } = require('../../../sim/episode');
const { makeProfile } = require('../../../sim/profile');
const lang = require('../../../lang');

jest.setTimeout(60000);

const ROOT = path.join(__dirname, '..', '..', '..');
const dirs = [];
afterAll(() => dirs.forEach((d) => fs.rmSync(d, { recursive: true, force: true })));

function setup() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-robot-'));
  dirs.push(dir);
  const robot = createRobotService();
  const handlers = createHandlers({ store: createProjectStore(dir), examplesDir: path.join(ROOT, 'examples'), shell: 'web', version: '0', robot });
  const events = [];
  const detach = robot.attach((event, data) => events.push({ event, data }));
  return { call: (m, p) => dispatch(handlers, m, p), events, detach, robot };
}

const maze1 = JSON.stringify(getArena('maze1'));
const solution = fs.readFileSync(path.join(ROOT, 'examples', 'maze1-solution.txt'), 'utf8');

describe('robot host service', () => {
  test('plays a program on the emulated brick with the outcome of the simulator, one event per step', async () => {
    const { call, events } = setup();
    const status = await call('robot.connect', { emulate: true, arena: maze1, speed: 50, pollMs: 2 });
    expect(status).toMatchObject({ path: 'emulated', kind: 'emulated' });
    expect(status.battery.millivolts).toBeGreaterThan(6000);
    const start = getArena('maze1').start[0];
    expect(status.pose.x).toBeCloseTo(start.x, 5);
    const steps = 25; // before its first bump: odometry cannot see wheels slip against a wall
    const outcome = await call('robot.play', { program: solution, steps });
    const sim = runEpisode({ program: lang.parse(solution), arena: getArena('maze1'), profile: makeProfile(), steps });
    for (const key of ['goalReached', 'steps', 'moves', 'turns', 'obstaclesDetected', 'bumps']) expect([key, outcome[key]]).toEqual([key, sim[key]]);
    const stepEvents = events.filter((e) => e.event === 'robot.step');
    expect(stepEvents.map((e) => e.data.step)).toEqual(Array.from({ length: outcome.steps }, (_, i) => i + 1));
    const [x, y] = sim.path[sim.path.length - 1];
    expect(Math.hypot(outcome.pose.x - x, outcome.pose.y - y)).toBeLessThan(2);
    expect(events.some((e) => e.event === 'robot.done')).toBe(true);
    await call('robot.disconnect');
    expect(events[events.length - 1]).toEqual({ event: 'robot.disconnected', data: { reason: 'terminated', expected: true } });
    expect(await call('robot.status')).toEqual({ connected: false });
  });

  test('drives, reads the sensors and refuses a second command while a program plays', async () => {
    const { call } = setup();
    await call('robot.connect', { emulate: true, arena: maze1, speed: 50, pollMs: 2 });
    const before = (await call('robot.status')).pose;
    const moved = await call('robot.drive', { command: 'forward', amount: 10 });
    expect(Math.hypot(moved.pose.x - before.x, moved.pose.y - before.y)).toBeCloseTo(10, 0);
    const turned = await call('robot.drive', { command: 'left', amount: 90 });
    expect(Math.abs(((turned.pose.heading - before.heading + 540) % 360) - 180)).toBeCloseTo(90, 0);
    const s = await call('robot.sensors');
    expect(typeof s.distanceCm).toBe('number');
    expect(s.colour).toHaveProperty('name');
    const run = call('robot.play', { program: 'forward', steps: 300 });
    await new Promise((r) => setTimeout(r, 50));
    await expect(call('robot.drive', { command: 'forward' })).rejects.toThrow(/a program is playing/);
    await call('robot.stop');
    const outcome = await run;
    expect(outcome.stopped).toBe(true);
    expect(outcome.steps).toBeLessThan(300);
    await call('robot.disconnect');
  });

  test('bad calls get specific messages', async () => {
    const { call } = setup();
    await expect(call('robot.drive', { command: 'forward' })).rejects.toThrow('robot.drive: no robot is connected; connect first');
    await expect(call('robot.drive', { command: 'jump' })).rejects.toThrow(/'command' must be one of 'forward'/);
    await expect(call('robot.connect', {})).rejects.toThrow(/give a port, a brick name, or emulate/);
    await expect(call('robot.connect', { emulate: true })).rejects.toThrow(/needs the arena/);
    await expect(call('robot.connect', { emulate: true, arena: '{"width": 10' })).rejects.toThrow(/robot.connect: .*arena/);
    await expect(call('robot.connect', { port: '/dev/evobot-no-such-port' })).rejects.toThrow(/could not connect to port \/dev\/evobot-no-such-port/);
    await call('robot.connect', { emulate: true, arena: maze1, speed: 50 });
    await expect(call('robot.play', { program: 'forward [', steps: 5 })).rejects.toThrow(/robot.play: .*line 1/);
    await call('robot.disconnect');
  });

  test('when the last client goes away the robot stops and the link closes', async () => {
    const { call, detach, robot } = setup();
    await call('robot.connect', { emulate: true, arena: maze1, speed: 50, pollMs: 2 });
    const run = call('robot.play', { program: 'forward', steps: 300 }).catch((err) => err);
    await new Promise((r) => setTimeout(r, 50));
    detach();
    const ended = await run;
    expect(ended.stopped === true || ended instanceof Error).toBe(true);
    for (let i = 0; i < 100 && (await robot.status()).connected; i++) await new Promise((r) => setTimeout(r, 20));
    expect(await robot.status()).toEqual({ connected: false });
  });
});
