'use strict';
// Issue 9's promise: with the emulator's REALISTIC defaults (Bluetooth latency and turnaround,
// motors that run on past every limit, the ultrasonic echo delay) a tethered run goes where
// `evobot run` goes, for every example and seeded random programs that bump into walls, in each
// maze: at every step the same 10 cm cell (support/same-outcome-programs.js: a cell within
// EDGE_CM of the simulator's body centre counts, as the mazes' poses sit on cell edges) and the
// same heading, and the same counters. The bridge makes it so (nxt-bridge/wheel-moves.js: every
// move ends on the drive train's wheel counts).
//
// What a real robot cannot match: its body drifts from the simulator's by fractions of a
// millimetre per move (a move and its corrections are separate motions), and a bump at a grazing
// angle turns that into centimetres. So every run is also played in the simulator from starts 5 mm
// and 0.2° away (DRIFT_CM, DRIFT_DEG): where the simulator's own run leaves its cells or headings (the run's knife-edge
// step, found, not listed), the claim ends; the twin must follow the simulator's cells and headings
// up to that step. A run whose counters change when the start moves by 0.5 mm is at a tie: its
// counters are compared on the ideal twin (same-outcome.test.js), its path here.
const { runEpisode } = require('../../sim/episode');
const { createRig } = require('./support/twin-rig');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');
const { makeProfile } = require('../../sim/profile');
const { ARENAS, programs, stepsIn, counters, atTie, departure, knifeEdgeStep } = require('./support/same-outcome-programs');

// Brick time is virtual and every run is in process (tests/nxt/support/twin-rig.js, no pty, no
// process): the runs take only the CPU they need. The same bridge over a real pty and the CLI:
// pty.test.js (Maze III's solution) and shared-arena-pty.test.js.
test.each(ARENAS)('realistic emulator: in %s every program follows `evobot run` cell for cell and heading for heading', async (name) => {
  const arena = getArena(name);
  const world = createWorld(arena, makeProfile()); // built once, reset for each program
  const [start] = arena.start;
  const seen = [];
  for (const [label, program] of programs) {
    const steps = stepsIn(name);
    // No cycle extrapolation: the path holds the pose after every step.
    const sim = runEpisode({ program, arena, profile: world.profile, steps, cycleDetection: false });
    const tie = atTie(program, arena, counters(sim));
    const edge = knifeEdgeStep(program, arena, sim);
    const rig = await createRig({ arena: name, world, realistic: true, replyTimeoutMs: 10000, robot: { pollMs: 20 } });
    try {
      const path = [[start.x, start.y, start.heading]];
      const out = await rig.robot.run(program, {
        steps,
        onStep({ step }) {
          const { x, y, heading } = rig.world.pose;
          path[step] = [x, y, heading];
        },
      });
      const left = departure(arena, sim.path, path); // the first step in another cell or heading, or null
      const what = `${label}: first step off the simulator's cells or headings (the run is knife-edge from step ${edge})`;
      expect([what, left === null || (edge !== null && left >= edge) ? 'followed' : left]).toEqual([what, 'followed']);
      if (!tie) expect([label, counters(out)]).toEqual([label, counters(sim)]);
      seen.push({ out, tie, edge });
    } finally {
      await rig.robot.terminate();
    }
  }
  // Ties and knife-edge runs are the exception; the runs compared bump, see obstacles and (but in
  // Maze III, whose only goal-reaching run is at a tie: docs/nxt.md) reach the goal.
  const counted = seen.filter((r) => !r.tie).map((r) => r.out);
  expect(counted.length).toBeGreaterThanOrEqual(programs.length - 2);
  expect(counted.some((r) => r.bumps > 0)).toBe(true);
  expect(counted.some((r) => r.obstaclesDetected > 0)).toBe(true);
  if (name !== 'maze3') expect(counted.some((r) => r.goalReached)).toBe(true);
  const whole = seen.filter((r) => r.edge === null).map((r) => r.out); // followed to their last step
  expect(whole.length).toBeGreaterThanOrEqual(programs.length - 5);
  expect(whole.some((r) => r.bumps > 0)).toBe(true);
}, 600000);
