/**
 * @jest-environment node
 */
'use strict';
// Two NXTs at once on the host side: calls name their link, the second link's events say so, each
// link is its own brick with its own twin (emulated in the host, both in one arena), and a robot of
// several starts where its tab says.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createHandlers, dispatch } = require('../../../app/host/handlers');
const { createProjectStore } = require('../../../app/host/project-store');
const { createRobotLinks } = require('../../../app/host/robot-links');
const { getArena } = require('../../../sim/arenas');
const { runRobots } = require('../../../sim/arena-robots');
const lang = require('../../../lang');

jest.setTimeout(60000);

const ROOT = path.join(__dirname, '..', '..', '..');
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-links-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

const colour = getArena('colour');
const arena = JSON.stringify(colour);

test('two emulated bricks at once: each link its own robot and twin, the second one\'s events tagged', async () => {
  const links = createRobotLinks();
  const handlers = createHandlers({ store: createProjectStore(dir), examplesDir: path.join(ROOT, 'examples'), shell: 'web', version: '0', robot: links.first, secondRobot: links.second });
  const call = (m, p) => dispatch(handlers, m, p);
  const events = [];
  const detach = links.attach((event, data) => events.push({ event, data }));

  const first = await call('robot.connect', { emulate: true, arena, speed: 50, pollMs: 2 });
  const second = await call('robot.connect', { link: 2, emulate: true, arena, speed: 50, pollMs: 2, start: JSON.stringify(colour.start[1]) });
  expect(first.pose).toMatchObject({ x: colour.start[0].x, y: colour.start[0].y });
  expect(second.pose).toMatchObject({ x: colour.start[1].x, y: colour.start[1].y, heading: colour.start[1].heading });

  const programs = ['ifelse (obstacle-ahead?) [ right 90 ] [ forward ]', 'left 90 forward'];
  const [a, b] = await Promise.all([
    call('robot.play', { program: programs[0], steps: 20 }),
    call('robot.play', { link: 2, program: programs[1], steps: 20 }),
  ]);
  programs.forEach((text, i) => {
    const sim = runRobots({ arena: colour, robots: [{ program: lang.parse(text), start: colour.start[i] }], steps: 20 }).robots[0];
    const outcome = [a, b][i];
    for (const key of ['goalReached', 'steps', 'moves', 'turns', 'bumps']) expect([i, key, outcome[key]]).toEqual([i, key, sim[key]]);
  });
  const steps = (link) => events.filter((e) => e.event === 'robot.step' && (e.data.link === 2) === (link === 2)).length;
  expect([steps(1), steps(2)]).toEqual([20, 20]);

  await call('robot.disconnect', { link: 2 });
  expect(events[events.length - 1]).toEqual({ event: 'robot.disconnected', data: { reason: 'terminated', expected: true, link: 2 } });
  expect(await call('robot.status', { link: 2 })).toEqual({ connected: false });
  expect(await call('robot.status')).toMatchObject({ connected: true, kind: 'emulated' });
  await call('robot.disconnect');
  detach();
});

test('both links\' emulated bricks drive in ONE arena in the host: each sees, feels and blocks the other', async () => {
  const links = createRobotLinks();
  const handlers = createHandlers({ store: createProjectStore(dir), examplesDir: path.join(ROOT, 'examples'), shell: 'web', version: '0', robot: links.first, secondRobot: links.second });
  const call = (m, p) => dispatch(handlers, m, p);
  const detach = links.attach(() => {});
  // Facing each other, 50 cm apart: each sensor (8 cm ahead) sees the other body 34 cm away.
  await call('robot.connect', { emulate: true, arena, speed: 50, pollMs: 2, start: JSON.stringify({ x: 120, y: 90, heading: 0 }) });
  await call('robot.connect', { link: 2, emulate: true, arena, speed: 50, pollMs: 2, start: JSON.stringify({ x: 170, y: 90, heading: 180 }) });
  expect((await call('robot.sensors')).distanceCm).toBe(34);
  expect((await call('robot.sensors', { link: 2 })).distanceCm).toBe(34);
  // Robot 1 drives until its bumper meets robot 2's front (its odometry can only over-count: the
  // wheels slip until the bumper is seen): both feel it, and each still sees the other right ahead.
  const { pose } = await call('robot.drive', { command: 'forward-until-bump' });
  expect(pose.x).toBeGreaterThan(152);
  const [one, two] = [await call('robot.sensors'), await call('robot.sensors', { link: 2 })];
  expect([one.bumped, one.distanceCm, two.bumped, two.distanceCm]).toEqual([true, 0, true, 0]);
  // A brick cannot be connected where the other one stands.
  await call('robot.disconnect');
  await expect(call('robot.connect', { emulate: true, arena, start: JSON.stringify({ x: 165, y: 90, heading: 0 }) }))
    .rejects.toThrow(/robot\.connect: the emulated robot cannot join the arena: robots 'Emulated NXT 2' and 'Emulated NXT' would start inside each other/);
  await call('robot.disconnect', { link: 2 });
  detach();
});

test('a bad link or start pose is refused, saying what is expected', async () => {
  const links = createRobotLinks();
  const handlers = createHandlers({ store: createProjectStore(dir), examplesDir: path.join(ROOT, 'examples'), shell: 'web', version: '0', robot: links.first, secondRobot: links.second });
  await expect(dispatch(handlers, 'robot.status', { link: 3 })).rejects.toThrow("robot.status: 'link' must be 1 or 2 (the first or second robot link)");
  await expect(dispatch(handlers, 'robot.connect', { link: 2, emulate: true, arena, start: '{"x": 1}' })).rejects.toThrow(`robot.connect: 'start' must be a start pose {"x", "y", "heading"} of numbers`);
  await expect(dispatch(handlers, 'robot.connect', { link: 2, emulate: true, arena, start: '{x' })).rejects.toThrow(/^robot\.connect: 'start' is not valid JSON/);
});
