'use strict';
// Every back-end is a map from each word of lang/primitives.js to its implementation: a word the
// language gains must be wired in each, and a back-end must not answer words the language lacks.
const { PRIMITIVES } = require('../../lang/primitives');
const { contractGaps, checkPrimitiveMap } = require('../../lang/robot-contract');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { simRobotOf } = require('../../sim/sim-robot');
const { createNxtRobot } = require('../../nxt-bridge/robot');
const { NXC_PRIMITIVES } = require('../../nxc/generate');
const { createArenaRobot } = require('../../sim/arena-robots');
const { createMatterEvaluator } = require('../../bench/baselines/colour-arena-matter');

const quietLink = { on() {}, call: async () => ({}), send: async () => {}, sendBurst: async () => {}, close: async () => {} };

const backEnds = {
  'the simulator (continuous arena)': () => simRobotOf(createWorld(getArena('colour'), makeProfile())).primitives,
  'the simulator (grid arena)': () => simRobotOf(createWorld(getArena('santa-fe'), makeProfile())).primitives,
  'the tethered NXT': () => createNxtRobot(quietLink).primitives,
  'the NXC generator': () => NXC_PRIMITIVES,
  'a robot of several in one arena': () => createArenaRobot(simRobotOf(createWorld(getArena('colour'), makeProfile()))).primitives,
  "the bench's matter-js baseline": () => createMatterEvaluator({ arena: getArena('colour') }).primitives,
};

describe.each(Object.keys(backEnds))('%s', (name) => {
  test('implements every primitive of the language, and nothing else', () => {
    const map = backEnds[name]();
    expect(Object.keys(map).sort()).toEqual(PRIMITIVES.map((p) => p.name).sort());
    expect(contractGaps(map)).toEqual({ missing: [], extra: [] });
  });
});

test('a map lacking a word, or with one the language does not have, is refused by name', () => {
  const full = Object.fromEntries(PRIMITIVES.map((p) => [p.name, () => false]));
  const { beep, ...withoutBeep } = full;
  expect(typeof beep).toBe('function');
  expect(() => checkPrimitiveMap(withoutBeep, 'a test robot')).toThrow(/a test robot's primitive map lacks beep/);
  expect(() => checkPrimitiveMap({ ...full, jump: () => false }, 'a test robot')).toThrow(/has words the language does not: jump/);
  expect(checkPrimitiveMap(full, 'a test robot')).toBe(full);
});
