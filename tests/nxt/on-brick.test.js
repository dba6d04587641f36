'use strict';
// Issue 10's proof: a program compiled by the real nbc, uploaded with the system commands and run
// by the emulated NXT's VM (nxt-bridge/emulator/vm/) ends as `evobot run` ends: the same counters
// and the twin's end pose on the simulator's, for every example and seeded random programs, in
// the mazes, the colour arena and on the line track. The brick is the realistic one of `evobot nxt
// emulate` (its motors run on, lag and coast; the sonar's echo takes its time), which the program
// must master as on a real brick. All on virtual brick time.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { randomProgram } = require('../../lang/testing/random-ast');
const { generateNxc } = require('../../nxc/generate');
const { compileNxc, findNbc } = require('../../nxc/compile-node');
const { uploadFile, runOnBrick, readWhole, outcomeOf } = require('../../nxt-bridge/on-brick');
const { getArena } = require('../../sim/arenas');
const { timeoutError } = require('../../nxt-bridge/errors');
const { createVirtualBrick } = require('./support/virtual-brick');
const { instructionsOf } = require('../../nxt-bridge/emulator/vm/vm');

const EXAMPLES = path.join(__dirname, '../../examples');
const example = (file) => lang.parse(fs.readFileSync(path.join(EXAMPLES, file), 'utf8'), { source: file });
// The brick's `random` is its own generator, not the simulator's stream, and its colour sensor
// reads where `colour-ahead?` looks (docs/nxt.md): the random programs are drawn without either.
// They must drive and look, or they would test little.
const sameOnBoth = (ast) => !/"type":"Random"|"name":"colour"/.test(JSON.stringify(ast));
const drivesAndLooks = (ast) => /"name":"forward"/.test(JSON.stringify(ast)) && /obstacle-ahead\?|bumped\?|colour-ahead\?/.test(JSON.stringify(ast));
function compilesForBrick(ast) {
  try {
    generateNxc(ast);
    return true;
  } catch (err) {
    if (err.name !== 'NxcError') throw err;
    return false; // recursion: the simulator's only
  }
}

function randomPrograms(count, from) {
  const out = [];
  for (let seed = from; out.length < count; seed++) {
    const ast = randomProgram(seed);
    if (sameOnBoth(ast) && drivesAndLooks(ast) && compilesForBrick(ast)) out.push([seed, ast]);
  }
  return out;
}
const ARENA_OF = {
  'maze1-solution.txt': 'maze1', 'maze2-solution.txt': 'maze2', 'maze3-solution.txt': 'maze3',
  'line-follower.txt': 'line', 'listing-5-5.txt': 'colour', 'listing-5-7.txt': 'colour',
  'subsumption-roamer.txt': 'colour', 'santa-fe-ant.txt': 'maze2',
};
const POSE_CM = 0.05;
const HEADING_DEG = 0.05;
const angleDiff = (a, b) => Math.abs(((a - b + 540) % 360) - 180);

const cases = [
  // The maze solutions for the full budget (Maze I and II reach their goals at steps 149 and 298), the rest for 100 steps.
  ...fs.readdirSync(EXAMPLES).filter((f) => f.endsWith('.txt')).sort()
    .map((f) => [f, example(f), ARENA_OF[f] || 'maze1', /^maze\d-solution/.test(f) ? 300 : 100]),
  ...randomPrograms(4, 1).map(([seed, ast], i) => [`randomProgram(${seed})`, ast, ['maze1', 'maze3', 'colour', 'line'][i], 100]),
];

const nbc = findNbc();
const maybe = nbc.found ? describe : describe.skip;
if (!nbc.found && process.env.CI) throw new Error('nbc is not installed: .ci/run must install the Debian package nbc');

maybe('a program on the brick ends as `evobot run` ends', () => {
  test('every example on its arena, and random programs (counters, end pose, uploaded bytes)', async () => {
    const seen = [];
    for (const [name, program, arena, steps] of cases) {
      const brick = createVirtualBrick({ arena });
      const sim = runEpisode({ program, arena, profile: brick.profile, steps });
      const rxe = compileNxc(generateNxc(program, brick.profile, { steps, goal: 'marker' }));
      expect([name, instructionsOf(rxe).missing]).toEqual([name, []]); // every instruction, run or not, is one the VM has
      await uploadFile(brick.link, 'evobot.rxe', rxe);
      expect(Buffer.from(await readWhole(brick.link, 'evobot.rxe')).equals(rxe)).toBe(true);
      const out = await runOnBrick(brick.link, 'evobot.rxe', { sleep: brick.sleep, pollMs: 100 });
      const counters = (r) => [r.goalReached, r.steps, r.moves, r.turns, r.obstaclesDetected, r.bumps];
      expect([name, arena, counters({ ...out, goalReached: out.goal === 1, obstaclesDetected: out.obstacles })])
        .toEqual([name, arena, counters(sim)]);
      const [x, y, heading] = sim.path[sim.path.length - 1];
      const { pose } = brick.world;
      expect([name, Math.hypot(pose.x - x, pose.y - y) < POSE_CM, angleDiff(pose.heading, heading) < HEADING_DEG]).toEqual([name, true, true]);
      // The odometry path the result file gives (the wheel counts after each move and turn): where no
      // wall made the wheels slip, it ends on the simulator's end pose.
      const odometry = outcomeOf(out, steps, brick.profile, getArena(arena).start[0]).path;
      const logged = sim.moves + sim.turns + 1;
      expect([name, name.startsWith('random') ? odometry.length <= logged : odometry.length === logged]).toEqual([name, true]);
      const end = odometry[odometry.length - 1];
      if (sim.bumps === 0) expect([name, Math.hypot(end.x - x, end.y - y) < POSE_CM, angleDiff(end.heading, heading) < HEADING_DEG]).toEqual([name, true, true]);
      expect(brick.firmware.lastRun).toMatchObject({ fileName: 'evobot.rxe', status: 'stopped' });
      seen.push(out);
    }
    // The comparison covers runs that reach the goal, bump, turn and see obstacles (it tests something).
    expect(seen.some((r) => r.goal === 1)).toBe(true);
    expect(seen.some((r) => r.bumps > 0)).toBe(true);
    expect(seen.some((r) => r.obstacles > 0)).toBe(true);
    expect(seen.some((r) => r.bumps === 0)).toBe(true); // the odometry's end pose was compared at least once
  }, 240000);

  test('polls the brick answers late are asked again (the program needs no link); a silent link ends the run', async () => {
    const rxe = compileNxc(generateNxc(lang.parse('forward'), undefined, { steps: 3, goal: 'none' }));
    const withLatePolls = (late) => {
      const brick = createVirtualBrick({ arena: 'maze1' });
      const request = brick.link.request.bind(brick.link);
      let polls = 0;
      brick.link.request = (command, ...rest) => {
        if (command === 'getCurrentProgramName' && ++polls <= late) return Promise.reject(timeoutError(command, 1000));
        return request(command, ...rest);
      };
      return uploadFile(brick.link, 'evobot.rxe', rxe).then(() => runOnBrick(brick.link, 'evobot.rxe', { sleep: brick.sleep, pollMs: 100 }));
    };
    await expect(withLatePolls(4)).resolves.toMatchObject({ steps: 3, moves: 3, stopped: false });
    await expect(withLatePolls(5)).rejects.toThrow(/no reply from the NXT to getCurrentProgramName/);
  });

  test('the outcome does not depend on the VM\'s instruction rate', async () => {
    const program = example('maze1-solution.txt'); // it pushes walls in its first 40 steps
    const rxe = compileNxc(generateNxc(program, undefined, { steps: 40, goal: 'marker' }));
    const outcomes = [];
    // A real brick runs about 130 per ms (firmware 1.29 takes 0.77 s for 10,000 iterations of an
    // NXC for loop, 10 instructions each); the emulator's default is 50.
    for (const instructionsPerMs of [20, 50, 400]) {
      const brick = createVirtualBrick({ arena: 'maze1', firmware: { instructionsPerMs } });
      await uploadFile(brick.link, 'evobot.rxe', rxe);
      const out = await runOnBrick(brick.link, 'evobot.rxe', { sleep: brick.sleep, pollMs: 100 });
      const { x, y, heading } = brick.world.pose;
      // Not the wheels' counts: pushing a wall they slip until the bumper's poll stops them, and
      // how soon that comes depends on the rate (docs/nxt.md, "tacho after a bump").
      const { left, right, path: counts, ...counters } = out;
      expect(Number.isInteger(left) && Number.isInteger(right) && counts.length > 0).toBe(true);
      outcomes.push({ ...counters, x, y, heading });
    }
    expect(outcomes[0].bumps).toBeGreaterThan(0); // the case where the rate could matter
    expect(outcomes[0].steps).toBe(40);
    expect(outcomes[1]).toEqual(outcomes[0]);
    expect(outcomes[2]).toEqual(outcomes[0]);
  }, 120000);
});
