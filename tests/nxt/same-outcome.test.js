'use strict';
// Issue 6's "same outcome" on the ideal twin (`--ideal`: zero latency, ideal motors): a tethered run
// on the emulated NXT (in process, its twin in the maze) gives exactly the counters of the
// simulator's run and its end pose. Sim and robot share the drive train (sim/drive-train.js), so
// this holds by construction, not within a tolerance. The realistic emulator is compared on every
// run in same-outcome-realistic.test.js (cell path and headings, and counters where not at a tie);
// the counters of the runs at a tie, which no real robot can be expected to reproduce, are
// compared here, exactly.
const { runEpisode } = require('../../sim/episode');
const { createRig } = require('./support/twin-rig');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { ARENAS, programs, stepsIn, counters, angleDiff, atTie } = require('./support/same-outcome-programs');

// The twin's end pose against the simulator's: the same arithmetic, so only float printing could differ.
const POSE_CM = 0.05;
const HEADING_DEG = 0.05;

// Brick time is virtual (tests/nxt/support/twin-rig.js): the runs take only the CPU they need.
test('ideal twin: every run at a tie ends as `evobot run` ends, end pose and all', async () => {
  const seen = [];
  for (const name of ARENAS) {
    const arena = getArena(name);
    const world = createWorld(arena, makeProfile()); // built once, reset for each program
    for (const [label, program] of programs) {
      const sim = runEpisode({ program, arena, profile: world.profile, steps: stepsIn(name) });
      if (!atTie(program, arena, counters(sim))) continue;
      const rig = await createRig({ arena: name, world, replyTimeoutMs: 10000, robot: { pollMs: 20 } });
      try {
        const out = await rig.robot.run(program, { steps: stepsIn(name) });
        const what = `${label} in ${name}`;
        expect([what, counters(out)]).toEqual([what, counters(sim)]);
        const [x, y, heading] = sim.path[sim.path.length - 1];
        const { pose } = rig.world;
        expect([what, Math.hypot(pose.x - x, pose.y - y) < POSE_CM, angleDiff(pose.heading, heading) < HEADING_DEG]).toEqual([what, true, true]);
        seen.push(out);
      } finally {
        await rig.robot.terminate();
      }
    }
  }
  // Today four runs: two reach the goal by a hair, two ride a wall's edge into it (docs/nxt.md).
  expect(seen.length).toBeGreaterThan(0);
  expect(seen.some((r) => r.goalReached)).toBe(true);
  expect(seen.some((r) => r.bumps > 0)).toBe(true);
}, 600000);
