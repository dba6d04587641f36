'use strict';
// The one program loop: the sync driver and the async driver run the same source, so a robot
// whose actions answer promises counts exactly what the simulator counts.
const lang = require('../../lang');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { createSimRobot } = require('../../sim/sim-robot');
const { runProgram, runProgramAsync } = require('../../sim/run-program');
const { ACTION_NAMES } = require('../../lang/primitives');

const PROGRAM = lang.compile(lang.parse('ifelse (obstacle-ahead?) [ right 90 ] [ forward ] ifelse (random 4) = 0 [ left 30 ] [ beep ]'));

function simRobot() {
  const world = createWorld(getArena('maze1'), makeProfile(), { seed: 1 });
  const robot = createSimRobot(world);
  robot.prepare(PROGRAM);
  return robot;
}

/** The same robot with every action answering a promise, as the NXT's do. */
function promising(robot) {
  const primitives = { ...robot.primitives };
  for (const name of ACTION_NAMES) primitives[name] = (arg) => Promise.resolve(robot.primitives[name](arg));
  return { ...robot, primitives, idle: () => Promise.resolve(robot.idle()) };
}

test('the async driver counts what the sync driver counts', async () => {
  const budget = { steps: 200, seed: 5 };
  const sync = runProgram(PROGRAM, simRobot(), budget);
  const asyncRobot = promising(simRobot());
  const viaPromises = await runProgramAsync(PROGRAM, asyncRobot, budget);
  expect(viaPromises).toEqual(sync);
  expect(sync.moves + sync.turns).toBeGreaterThan(50);
  expect(sync.obstaclesDetected).toBeGreaterThan(0);
});

test('the sync driver refuses a robot that answers with a promise', () => {
  expect(() => runProgram(PROGRAM, promising(simRobot()), { steps: 10, seed: 0 })).toThrow(/runProgramAsync/);
});

test('a robot that is interrupted stops the run, and a rejected action reaches the caller', async () => {
  const robot = simRobot();
  let calls = 0;
  const stopping = { ...robot, interrupted: () => ++calls > 4 };
  const run = runProgram(PROGRAM, stopping, { steps: 100, seed: 0 });
  expect(run).toMatchObject({ stopped: true, steps: 4 });
  const failing = promising(simRobot());
  failing.primitives = { ...failing.primitives, forward: () => Promise.reject(new Error('link lost')) };
  await expect(runProgramAsync(PROGRAM, failing, { steps: 100, seed: 0 })).rejects.toThrow('link lost');
});

test("the simulator's act (ACT_BY_WORD) does what its map's entries do: the same run with it and with a copy of the map", () => {
  const { ACT_BY_WORD } = require('../../lang/robot-contract');
  const every = lang.compile(lang.parse(`
    repeat 3 [ forward ] left 30 backward right turn-around forward-until-bump stop wait 100 beep
    ifelse (random 3) = 0 [ right 45 ] [ forward ]`));
  const withAct = simRobot();
  const viaMap = simRobot();
  viaMap.primitives = { ...viaMap.primitives }; // entries copied, act not (it is not enumerable)
  // The copy's entries are what the generic act calls: each action's own entry, by its word.
  const called = [];
  const ACTIONS = ['forward', 'backward', 'left', 'right', 'turn-around', 'forward-until-bump', 'stop', 'wait', 'beep'];
  for (const name of ACTIONS) {
    const entry = viaMap.primitives[name];
    viaMap.primitives[name] = (arg) => { if (!called.includes(name)) called.push(name); return entry(arg); };
  }
  expect(typeof withAct.primitives[ACT_BY_WORD]).toBe('function');
  expect(viaMap.primitives[ACT_BY_WORD]).toBeUndefined();
  withAct.prepare(every);
  viaMap.prepare(every);
  const budget = { steps: 250, seed: 3 };
  const run = runProgram(every, withAct, budget);
  expect(runProgram(every, viaMap, budget)).toEqual(run);
  expect([...called].sort()).toEqual([...ACTIONS].sort());
  expect(withAct.world.pose).toEqual(viaMap.world.pose);
  expect(run.moves).toBeGreaterThan(50);
  expect(run.turns).toBeGreaterThan(50);
});
