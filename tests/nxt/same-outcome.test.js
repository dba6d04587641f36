'use strict';
// Issue 6's "same outcome": a tethered run on the emulated NXT (in process, its twin in the maze)
// gives exactly the counters of the simulator's run, for every example and some random programs,
// in each maze, over the full 300-step budget. Sim and robot share the drive train
// (sim/drive-train.js), so this holds by construction, not within a tolerance.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { randomProgram } = require('../../lang/testing/random-ast');
const { createRig } = require('./support/twin-rig');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');

const EXAMPLES = path.join(__dirname, '../../examples');
// Maze III's solution reaches its goal at step 326: that maze gets a 400-step budget.
const stepsIn = (arena) => (arena === 'maze3' ? 400 : 300);
// Random programs that move, turn, bump and look (seeded, so the same programs every run). The
// seeds were picked before the Table 3.1 words existed: drawing without them keeps those programs
// (tests/nxt/table-3-1.test.js runs programs that use them).
const RANDOM_SEEDS = [27, 47, 59];
const LATER_WORDS = ['terminate', 'heading', 'tacho', 'error?'];
// The twin's end pose against the simulator's: the same arithmetic, so only float printing could differ.
const POSE_CM = 0.05;
const HEADING_DEG = 0.05;

const programs = [
  ...fs.readdirSync(EXAMPLES).filter((f) => f.endsWith('.txt')).sort()
    .map((f) => [f, lang.parse(fs.readFileSync(path.join(EXAMPLES, f), 'utf8'), { source: f })]),
  ...RANDOM_SEEDS.map((seed) => [`randomProgram(${seed})`, randomProgram(seed, { without: LATER_WORDS })]),
];

const counters = ({ goalReached, steps, moves, turns, obstaclesDetected, bumps, fitness }) =>
  ({ goalReached, steps, moves, turns, obstaclesDetected, bumps, maze: fitness.maze });
const angleDiff = (a, b) => Math.abs(((a - b + 540) % 360) - 180);

// Brick time is virtual (tests/nxt/support/twin-rig.js): the runs take only the CPU they need.
// The ideal twin (zero latency, ideal motors): the same counters and the same end pose, exactly.
test.each(['maze1', 'maze2', 'maze3'])('ideal twin: in %s every program ends as `evobot run` ends', async (arena) => {
  const seen = [];
  const world = createWorld(getArena(arena), makeProfile()); // built once, reset for each program
  for (const [name, program] of programs) {
    const rig = await createRig({ arena, world, replyTimeoutMs: 10000, robot: { pollMs: 20 } });
    try {
      const sim = runEpisode({ program, arena, profile: rig.profile, steps: stepsIn(arena) });
      const out = await rig.robot.run(program, { steps: stepsIn(arena) });
      expect([name, counters(out)]).toEqual([name, counters(sim)]);
      const [x, y, heading] = sim.path[sim.path.length - 1];
      const { pose } = rig.world;
      expect([name, Math.hypot(pose.x - x, pose.y - y) < POSE_CM, angleDiff(pose.heading, heading) < HEADING_DEG]).toEqual([name, true, true]);
      seen.push(out);
    } finally {
      await rig.robot.terminate();
    }
  }
  // The comparison covers runs that reach the goal, bump and see obstacles (it tests something).
  expect(seen.some((r) => r.goalReached)).toBe(true);
  expect(seen.some((r) => r.bumps > 0)).toBe(true);
  expect(seen.some((r) => r.obstaclesDetected > 0)).toBe(true);
}, 600000);
