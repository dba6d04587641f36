'use strict';
// Several robots in one arena: they see and block each other, never overlap, and the outcome does
// not depend on the order they are listed in.
const lang = require('../../lang');
const { validateArena } = require('../../sim/arenas');
const { runRobots } = require('../../sim/arena-robots');
const { runEpisode } = require('../../sim/episode');

const { CORRIDOR, WEST_START, EAST_START, BODY_RADIUS: RADIUS } = require('../support/corridor');

const corridor = validateArena(CORRIDOR, 'corridor.json');
const west = { name: 'west', start: WEST_START };
const east = { name: 'east', start: EAST_START };
const program = (text) => lang.parse(text);

function byName(run) {
  return Object.fromEntries(run.robots.map((r) => [r.name, r]));
}

test('two robots driving at each other down a corridor bump and stop, never passing or overlapping', () => {
  const forward = program('forward');
  const run = byName(runRobots({ arena: corridor, robots: [{ ...west, program: forward }, { ...east, program: forward }], steps: 40 }));
  for (let s = 0; s < run.west.path.length; s += 1) {
    const [wx, wy] = run.west.path[s];
    const [ex, ey] = run.east.path[s];
    expect(wx).toBeLessThan(ex);
    expect(Math.hypot(ex - wx, ey - wy)).toBeGreaterThanOrEqual(2 * RADIUS - 1e-6);
  }
  expect(run.west.bumps).toBeGreaterThan(10); // pressed against each other from about step 13 on
  expect(run.east.bumps).toBe(run.west.bumps);
  const [wx] = run.west.path[40];
  const [ex] = run.east.path[40];
  expect(ex - wx).toBeLessThan(2 * RADIUS + 10); // they met in the middle, within a step of touching
});

test('each robot\'s ultrasonic sensor sees the other one', () => {
  const careful = program('ifelse (obstacle-ahead?) [ stop ] [ forward ]');
  const run = byName(runRobots({ arena: corridor, robots: [{ ...west, program: careful }, { ...east, program: careful }], steps: 30, trace: true }));
  expect(run.west.obstaclesDetected).toBeGreaterThan(0);
  expect(run.east.obstaclesDetected).toBe(run.west.obstaclesDetected);
  expect(run.west.bumps + run.east.bumps).toBe(0); // they stopped before touching
  const last = run.west.frames[run.west.frames.length - 1];
  expect(last.distanceCm).toBeLessThan(10); // what it sees ahead is the other robot, not the far wall
  // Alone in the corridor, the same robot drives on to the far wall instead.
  const alone = runRobots({ arena: corridor, robots: [{ ...west, program: careful }], steps: 30 }).robots[0];
  expect(alone.path[30][0]).toBeGreaterThan(run.west.path[30][0] + 50);
});

test('the outcome does not depend on the order the robots are listed in', () => {
  const roam = program('ifelse (obstacle-ahead?) [ right 60 ] [ forward ] if (random 5) = 0 [ left 20 ]');
  // Colours left out are handed out in listing order, so these give theirs.
  const third = { name: 'middle', colour: 'green', start: { x: 100, y: 15, heading: 90 }, program: program('forward left 30') };
  const listed = [{ ...west, colour: 'red', program: roam }, { ...east, colour: 'blue', program: roam }, third];
  const a = runRobots({ arena: corridor, robots: listed, steps: 120, seed: 3 });
  const b = runRobots({ arena: corridor, robots: [listed[2], listed[0], listed[1]], steps: 120, seed: 3 });
  expect(byName(b)).toEqual(byName(a));
  expect(b.visits).toEqual(a.visits);
  expect(a.visits.counts.reduce((x, y) => x + y, 0)).toBe(a.robots.reduce((n, r) => n + r.visits.counts.reduce((x, y) => x + y, 0), 0));
});

test('one robot alone gives runEpisode\'s result', () => {
  const text = program('ifelse (obstacle-ahead?) [ right 90 ] [ forward ]');
  const alone = runRobots({ arena: 'maze1', robots: [{ program: text }], steps: 200 }).robots[0];
  const { name, colour, start, ...fields } = alone;
  expect({ name, colour }).toEqual({ name: 'robot 1', colour: 'red' });
  expect(start).toBeDefined();
  expect(fields).toEqual(runEpisode({ program: text, arena: 'maze1', steps: 200 }));
});

test('bad robot lists are refused, saying what is wrong', () => {
  const forward = program('forward');
  expect(() => runRobots({ arena: corridor, robots: [], steps: 5 })).toThrow(/1 to 8 robots, got 0/);
  expect(() => runRobots({ arena: corridor, robots: Array.from({ length: 9 }, () => ({ program: forward })), steps: 5 })).toThrow(/1 to 8 robots, got 9/);
  expect(() => runRobots({ arena: corridor, robots: [{ ...west, program: forward }, { ...west, program: forward }], steps: 5 })).toThrow(/two robots are named 'west'/);
  expect(() => runRobots({ arena: corridor, robots: [{ ...west, program: forward }, { name: 'x', start: { x: 35, y: 15 }, program: forward }], steps: 5 })).toThrow(/would start inside each other/);
  expect(() => runRobots({ arena: 'santa-fe', robots: [{ program: forward }], steps: 5 })).toThrow(/continuous arenas only/);
});
