'use strict';
// Several emulated bricks in one arena (nxt-bridge/emulator/shared-arena.js), each driven through
// its own link by its own NxtRobot, all on one virtual clock: they see and block each other as the
// simulator's robots do, and the outcome does not depend on the order the bricks are listed in.
const lang = require('../../lang');
const { validateArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { createDriveTrain } = require('../../sim/drive-train');
const { createEmulatedBricks } = require('../../nxt-bridge/transports/emulated');
const { createLink } = require('../../nxt-bridge/link');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { createVirtualClock } = require('../../nxt-bridge/clock');
const { realismOptions } = require('../../nxt-bridge/emulator/realism');

jest.setTimeout(120000);

const { CORRIDOR, WEST_START, EAST_START, BODY_RADIUS: RADIUS } = require('../support/corridor');

const corridor = validateArena(CORRIDOR, 'corridor.json');
const WEST = { name: 'WEST', start: WEST_START };
const EAST = { name: 'EAST', start: EAST_START };

/** The bricks in one arena, a link and a robot each; plays `programs[name]` on every brick at once. */
async function playTogether(listed, programs, { steps, seed = 0, realistic = false, stallAtWalls = false } = {}) {
  const clock = createVirtualClock();
  const profile = makeProfile();
  const realism = realismOptions(!realistic);
  const arena = createEmulatedBricks({ arena: corridor, profile, bricks: listed, seed, clock, stallAtWalls, ...realism.host, firmwareOptions: realism.firmware });
  const robots = arena.bricks.map((b) => {
    const link = createLink(b.transport, { sendSpacingMs: 0, replyTimeoutMs: 2000, clock });
    return { brick: b, robot: createNxtRobot(link, { profile, pollMs: 2, startPose: b.start, goal: 'none' }) };
  });
  try {
    await Promise.all(robots.map(({ robot }) => robot.start()));
    const outcomes = await Promise.all(robots.map(({ brick, robot }) => robot.run(lang.parse(programs[brick.name]), { steps, seed })));
    const tachos = await Promise.all(robots.map(({ robot }) => robot.tachoData()));
    return Object.fromEntries(robots.map(({ brick }, i) => [brick.name, { outcome: outcomes[i], pose: brick.world.pose, key: brick.world.poseKey(), tacho: tachos[i] }]));
  } finally {
    await Promise.all(robots.map(({ robot }) => robot.terminate()));
    arena.close();
  }
}

test('two emulated bricks driving at each other down a corridor bump and stop, never passing or overlapping', async () => {
  const run = await playTogether([WEST, EAST], { WEST: 'forward', EAST: 'forward' }, { steps: 20 });
  const gap = run.EAST.pose.x - run.WEST.pose.x;
  expect(gap).toBeGreaterThanOrEqual(2 * RADIUS - 1e-6);
  expect(gap).toBeLessThan(2 * RADIUS + 0.01); // bumper to bumper
  expect(run.WEST.outcome.bumps).toBeGreaterThan(0);
  expect(run.EAST.outcome.bumps).toBe(run.WEST.outcome.bumps);
  expect(run.WEST.pose.x).toBeCloseTo(200 - run.EAST.pose.x, 1); // they met in the middle
});

test('each brick\'s ultrasonic sensor sees the other brick, and stops before touching it', async () => {
  const careful = 'ifelse (obstacle-ahead?) [ stop ] [ forward ]';
  const run = await playTogether([WEST, EAST], { WEST: careful, EAST: careful }, { steps: 30 });
  expect(run.WEST.outcome.obstaclesDetected).toBeGreaterThan(0);
  expect(run.EAST.outcome.obstaclesDetected).toBe(run.WEST.outcome.obstaclesDetected);
  expect(run.WEST.outcome.bumps + run.EAST.outcome.bumps).toBe(0);
  const gap = run.EAST.pose.x - run.WEST.pose.x;
  expect(gap).toBeLessThan(2 * RADIUS + 10 + 5); // within the threshold (10 cm from the sensor, 8 cm ahead) and a step
  // Alone in the corridor, the same brick drives on to the far wall instead.
  const alone = await playTogether([WEST], { WEST: careful }, { steps: 30 });
  expect(alone.WEST.pose.x).toBeGreaterThan(run.WEST.pose.x + 40);
});

test('the outcome does not depend on the order the bricks are listed in (realistic motors and Bluetooth)', async () => {
  const roam = 'ifelse (obstacle-ahead?) [ right 60 ] [ forward ] if (random 5) = 0 [ left 20 ]';
  const middle = { name: 'MIDDLE', start: { x: 100, y: 15, heading: 90 } };
  const programs = { WEST: roam, EAST: roam, MIDDLE: 'forward left 30' };
  const a = await playTogether([WEST, EAST, middle], programs, { steps: 25, seed: 3, realistic: true });
  const b = await playTogether([middle, WEST, EAST], programs, { steps: 25, seed: 3, realistic: true });
  expect(b).toEqual(a);
  expect(a.WEST.outcome.bumps + a.EAST.outcome.bumps + a.MIDDLE.outcome.bumps).toBeGreaterThan(0); // they did meet
});

// `evobot nxt emulate --bricks N --stalling-wheels`: every brick's wheels stall at a wall.
test('with stalling wheels, a brick backing into the corridor\'s end stops there, its wheels stalled, and the run goes on', async () => {
  const slipping = await playTogether([WEST], { WEST: 'backward' }, { steps: 10, realistic: true });
  const stalling = await playTogether([WEST], { WEST: 'backward' }, { steps: 10, realistic: true, stallAtWalls: true });
  for (const run of [slipping, stalling]) {
    expect(run.WEST.outcome.steps).toBe(10);
    expect(run.WEST.pose.x).toBeCloseTo(RADIUS, 0); // against the wall 22 cm behind the start
  }
  // 10 steps of 5 cm: slipping wheels turn all 50 cm, stalled ones the 22 cm to the wall (and a few degrees).
  const train = createDriveTrain(makeProfile());
  expect(slipping.WEST.tacho.left).toBe(-10 * train.straightWheelDeg(5));
  expect(-stalling.WEST.tacho.left).toBeGreaterThanOrEqual(train.straightWheelDeg(22));
  expect(-stalling.WEST.tacho.left).toBeLessThan(train.straightWheelDeg(23));
});

test('with stalling wheels, two bricks driving at each other stall bumper to bumper: the other brick is a wall to their wheels', async () => {
  const programs = { WEST: 'forward', EAST: 'forward' };
  const slipping = await playTogether([WEST, EAST], programs, { steps: 15, realistic: true });
  const stalling = await playTogether([WEST, EAST], programs, { steps: 15, realistic: true, stallAtWalls: true });
  const train = createDriveTrain(makeProfile());
  for (const run of [slipping, stalling]) {
    expect(run.EAST.pose.x - run.WEST.pose.x).toBeGreaterThanOrEqual(2 * RADIUS - 1e-6);
    expect(run.EAST.pose.x - run.WEST.pose.x).toBeLessThan(2 * RADIUS + 0.5);
  }
  // Each body covers the 62 cm to the meeting; stalled wheels turn that far (and a few degrees), slipping
  // ones on until the robot has seen its bumper pressed.
  for (const name of ['WEST', 'EAST']) {
    expect(stalling[name].tacho.left).toBeLessThan(slipping[name].tacho.left);
    expect(stalling[name].tacho.left).toBeGreaterThanOrEqual(train.straightWheelDeg(61));
    expect(stalling[name].tacho.left).toBeLessThan(train.straightWheelDeg(64));
  }
});
