'use strict';
// `evobot run --robots N`: several robots in one arena from the command line.
const path = require('path');
const { main } = require('../../cli/main');

const ROOT = path.join(__dirname, '..', '..');
const ROAMER = path.join(ROOT, 'examples', 'subsumption-roamer.txt');
const MAZE1 = path.join(ROOT, 'examples', 'maze1-solution.txt');

async function evobot(args) {
  let out = '';
  let err = '';
  const code = await main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, readStdin: async () => '' });
  return { code, out, err };
}

test('--robots 2 --json gives a robots array with the one-robot fields for each, and the combined visits', async () => {
  const single = JSON.parse((await evobot(['run', '--arena', 'colour', '--program', ROAMER, '--steps', '100', '--json'])).out);
  const { code, out, err } = await evobot(['run', '--arena', 'colour', '--robots', '2', '--program', ROAMER, '--program', MAZE1,
    '--start', '40,40,0', '--start', '200,140,180', '--steps', '100', '--json']);
  expect(err).toBe('');
  expect(code).toBe(0);
  const r = JSON.parse(out);
  expect(r.robots).toHaveLength(2);
  for (const robot of r.robots) expect(Object.keys(robot).sort()).toEqual([...Object.keys(single), 'colour', 'name', 'start'].sort());
  expect(r.robots.map((x) => [x.name, x.start])).toEqual([['robot 1', { x: 40, y: 40, heading: 0 }], ['robot 2', { x: 200, y: 140, heading: 180 }]]);
  expect(r.robots[0].path[0]).toEqual([40, 40, 0]);
  expect(r.visits.counts).toEqual(r.robots[0].visits.counts.map((c, i) => c + r.robots[1].visits.counts[i]));
});

test('without --robots the output is the one-robot contract', async () => {
  const { out } = await evobot(['run', '--arena', 'colour', '--program', ROAMER, '--steps', '50', '--json']);
  expect(JSON.parse(out).robots).toBeUndefined();
});

test('wrong robot options are usage errors naming the problem', async () => {
  const twoPrograms = await evobot(['run', '--arena', 'colour', '--program', ROAMER, '--program', MAZE1]);
  expect(twoPrograms.code).toBe(2);
  expect(twoPrograms.err).toMatch(/several programs need --robots N/);
  const three = await evobot(['run', '--arena', 'colour', '--robots', '3', '--program', ROAMER, '--program', MAZE1]);
  expect(three.code).toBe(2);
  expect(three.err).toMatch(/--robots 3 takes one --program for all robots or 3 of them, got 2/);
  const badStart = await evobot(['run', '--arena', 'colour', '--robots', '2', '--program', ROAMER, '--start', '40;40']);
  expect(badStart.code).toBe(2);
  expect(badStart.err).toMatch(/--start expects x,y or x,y,heading/);
  const nine = await evobot(['run', '--arena', 'colour', '--robots', '9', '--program', ROAMER]);
  expect(nine.code).toBe(2);
  expect(nine.err).toMatch(/--robots must be at most 8/);
  const overlapping = await evobot(['run', '--arena', 'colour', '--robots', '2', '--program', ROAMER, '--start', '40,40', '--start', '45,40']);
  expect(overlapping.code).toBe(1);
  expect(overlapping.err).toMatch(/would start inside each other/);
  // A start the body cannot stand on is refused before anything runs, naming the pose and why.
  const outside = await evobot(['run', '--arena', 'maze1', '--robots', '2', '--program', ROAMER, '--start', '30,15', '--start', '5000,40']);
  expect(outside.code).toBe(2);
  expect(outside.err).toMatch(/--start '5000,40' \(robot 2\): a body of 8 cm radius there is not inside Maze I \(200 × 200 cm\)/);
  const inWall = await evobot(['run', '--arena', 'maze1', '--robots', '2', '--program', ROAMER, '--start', '20,100']);
  expect(inWall.code).toBe(2);
  expect(inWall.err).toMatch(/--start '20,100' \(robot 1\): a body of 8 cm radius there touches a wall or an obstacle/);
});
