'use strict';
// Issue 6: programs that use the Table 3.1 words heading, tacho and terminate give the same
// counters on the emulated NXT (its twin in the arena) as in the simulator. tacho reads the
// wheels' RotationCount, which slips against a wall on the robot but not in the simulator, so
// these programs keep clear of walls (checked: no bumps while tacho is read).
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { createRig } = require('./support/twin-rig');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { NxtLinkError } = require('../../nxt-bridge/errors');

const STEPS = 150;
const counters = ({ goalReached, steps, moves, turns, obstaclesDetected, bumps }) => ({ goalReached, steps, moves, turns, obstaclesDetected, bumps });

async function both(source, arena) {
  const program = lang.parse(source);
  const rig = await createRig({ arena, speed: 50, replyTimeoutMs: 10000 });
  try {
    const sim = runEpisode({ program, arena: rig.arena, profile: rig.profile, steps: STEPS });
    const robot = await rig.robot.run(program, { steps: STEPS });
    return { sim: counters(sim), robot: counters(robot) };
  } finally {
    await rig.robot.terminate();
  }
}

test.concurrent.each([
  // Exact values: each program ends at once only if the reporter reads what the simulator reads.
  ['box', 'left 90 right 30 ifelse heading = 60 [ terminate ] [ forward ]', 3],
  ['box', 'forward forward backward ifelse tacho = 143 [ terminate ] [ left 10 ]', 4],
  ['box', 'left 90 ifelse ROBOT::TACHO-DATA = 0 [ ifelse ROBOT::ANGLE-DATA = 90 [ terminate ] [ beep ] ] [ beep ]', 2],
  // Branching on both for a whole run, clear of the walls.
  ['maze1', 'ifelse obstacle-ahead? [ left 70 ] [ forward ] if tacho > 3000 [ terminate ]', null],
  ['box', 'ifelse tacho < 1000 [ ifelse obstacle-ahead? [ left 90 ] [ forward ] ] [ ifelse heading = 0 [ terminate ] [ right 30 ] ]', null],
  ['maze2', 'ifelse obstacle-ahead? [ ifelse heading < 180 [ right 90 ] [ left 90 ] ] [ forward ] if heading = 270 [ if tacho > 2000 [ terminate ] ]', null],
])('in %s `%s` ends alike', async (arena, source, steps) => {
  const { sim, robot } = await both(source, arena === 'box' ? undefined : arena);
  expect(robot).toEqual(sim);
  expect(sim.bumps).toBe(0);
  // Every program here ends by terminate, which only a reporter's reading leads to.
  if (steps !== null) expect(sim.steps).toBe(steps);
  else expect(sim.steps).toBeLessThan(STEPS);
}, 120000);

test('terminate coasts the motors and ends the run; the link stays for the next run', async () => {
  const rig = await createRig({ speed: 50 });
  try {
    const out = await rig.robot.run(lang.parse('forward terminate forward'), { steps: 20 });
    expect([out.steps, out.moves, rig.robot.isMoving]).toEqual([2, 1, false]);
    const again = await rig.robot.run(lang.parse('forward forward terminate'), { steps: 20 });
    expect([again.steps, again.moves]).toEqual([3, 2]);
  } finally {
    await rig.robot.terminate();
  }
});

test('error? turns true once the robot has reported an error during the run (a failed keep-alive)', async () => {
  const rig = await createRig({ speed: 50 });
  // The rig's link, except that one keep-alive after start() goes unanswered.
  let armed = false;
  const flaky = {
    ...rig.link,
    call: (name, values, opts) => {
      if (armed && name === 'keepAlive') {
        armed = false;
        return Promise.reject(new NxtLinkError('no reply from the NXT to keepAlive', 'TIMEOUT'));
      }
      return rig.link.call(name, values, opts);
    },
  };
  const robot = createNxtRobot(flaky, { profile: rig.profile, pollMs: 2, keepAliveMs: 20, startPose: rig.arena.start[0] });
  try {
    await robot.start();
    const before = await robot.run(lang.parse('ifelse error? [ terminate ] [ forward ]'), { steps: 3 });
    expect(before.steps).toBe(3); // nothing failed yet
    armed = true;
    // The next keep-alive (every 20 ms) fails while the program waits.
    const out = await robot.run(lang.parse('ifelse error? [ terminate ] [ wait 5 ]'), { steps: 100000 });
    expect(out.steps).toBeLessThan(100000);
    expect(robot.getErrors()).toMatch(/keepAlive/);
    // The error was before this run started: it does not count for it.
    expect((await robot.run(lang.parse('ifelse error? [ terminate ] [ beep ]'), { steps: 3 })).steps).toBe(3);
  } finally {
    await robot.terminate();
    await rig.robot.terminate();
  }
}, 120000);
