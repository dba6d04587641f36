'use strict';
// The Table 3.1 words in the simulator: heading, tacho, error? and terminate read and act as
// docs/language.md says. Values show through behaviour: a program ends (terminate) only when
// the reporter reads what it should, so the steps taken tell the value.
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { makeProfile } = require('../../sim/profile');
const { createDriveTrain } = require('../../sim/drive-train');

const profile = makeProfile();
const STEP_DEG = createDriveTrain(profile).straightWheelDeg(profile.stepLengthCm);
const run = (source, arena = 'maze1', steps = 50) => runEpisode({ program: lang.parse(source), arena, steps, profile });

test('terminate ends the episode after its step', () => {
  const r = run('forward forward terminate forward');
  expect([r.steps, r.moves]).toEqual([3, 2]);
  expect(run('ROBOT::TERMINATE').steps).toBe(1);
});

test.each([
  ['left 90', 90], ['right 90', 270], ['left 30 left 30', 60], ['turn-around', 180], ['right 45 left 45', 0], ['forward', 0],
])('heading after %s reads %i (whole degrees since the start, anticlockwise)', (moves, expected) => {
  const r = run(`${moves} ifelse heading = ${expected} [ terminate ] [ forward ]`);
  const movesTaken = moves.split(' ').filter((w) => /^[a-z]/.test(w)).length;
  expect(r.steps).toBe(movesTaken + 1);
});

test('heading counts from the start whichever way the arena starts the robot', () => {
  // Each arena's start faces its own way; before any turn both read 0.
  for (const arena of ['maze1', 'santa-fe']) expect(run('ifelse angle-data = 0 [ terminate ] [ forward ]', arena).steps).toBe(1);
});

test('tacho is the whole wheel degrees driven: forward up, backward down, turns nothing', () => {
  expect(STEP_DEG).toBe(143); // 5 cm on 40 mm wheels
  expect(run(`forward forward ifelse tacho = ${2 * STEP_DEG} [ terminate ] [ forward ]`).steps).toBe(3);
  expect(run(`forward backward backward left 90 ifelse tacho-data = ${-STEP_DEG} [ terminate ] [ forward ]`).steps).toBe(5);
  expect(run('left 90 right 30 ifelse tacho = 0 [ terminate ] [ forward ]').steps).toBe(3);
});

test('tacho stops growing when a wall stops the robot, and its programs are never extrapolated', () => {
  // Drive into a wall for good: every step bumps, so the wheel degrees stay put once there.
  const source = 'forward-until-bump set t tacho forward if tacho = :t [ terminate ]';
  const r = run(source, 'maze1', 300);
  expect(r.bumps).toBeGreaterThan(0);
  expect(r.steps).toBeLessThan(300);
  // A program that reads tacho runs step by step: the same with and without cycle detection.
  const looping = 'ifelse obstacle-ahead? [ right 90 ] [ forward ] if tacho > 4000 [ terminate ]';
  const fast = runEpisode({ program: lang.parse(looping), arena: 'maze1', steps: 300, profile });
  const slow = runEpisode({ program: lang.parse(looping), arena: 'maze1', steps: 300, profile, cycleDetection: false });
  expect(fast).toEqual(slow);
});

test('error? is false in the simulator, in every spelling', () => {
  for (const word of ['error?', 'errors?', 'ROBOT::GET_ERRORS']) {
    expect(run(`ifelse ${word} [ terminate ] [ forward ]`, 'maze1', 10).steps).toBe(10);
  }
});
