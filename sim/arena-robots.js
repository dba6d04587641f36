'use strict';
// Several robots in one continuous arena (1 to MAX_ROBOTS), each with its own program, start pose,
// colour and name. Each runs the one program loop (run-program.js); the loops go in lockstep: every
// robot chooses its step's action (sensing the arena as the last step left it), then the arena
// performs all of them at once, then every loop takes its result. Robots are circles to each
// other's ultrasonic sensor and bumpers, and no body enters another: each move sweeps against the
// others where they stood at the step's start, and two moves that would still meet (ends overlap,
// or paths cross) are both undone, their bumpers pressed. Nothing depends on the order the robots
// are listed in: each robot's noise has its own stream, seeded by its name.
const { PRIMITIVES, IDLE_WORD, wordIndex } = require('../lang/primitives');
const { checkPrimitiveMap } = require('../lang/robot-contract');
const { makeProfile } = require('./profile');
const { createSimRobot } = require('./sim-robot');
const { createRun, runSteps, runResult, actOf } = require('./run-program');
const { episodeResult, normaliseOptions, compiledOf, resolveArena } = require('./episode');
const { MAX_ROBOTS, ROBOT_COLOURS, robotError, placeRobots, worldOf, createOthersPlacer, meetingMoves } = require('./arena-bodies');

const MOVE_WORDS = new Set(['forward', 'backward', 'forward-until-bump'].map(wordIndex));
const BACKWARD = wordIndex('backward');
const OVERLAP_CM = 1e-6; // bodies closer than their radii by more than this overlap

/** The robots as given, placed (arena-bodies.js), each with its program. */
function normaliseRobots(arena, profile, robots) {
  const list = placeRobots(arena, profile, robots);
  for (const r of list) if (!r.program) throw robotError(`robot '${r.name}' has no program`);
  return list;
}

/**
 * One robot's side of the lockstep: its actions only note what it wants (the arena performs
 * them all at once); its reporters are the simulated robot's own.
 */
function createArenaRobot(simRobot) {
  const intent = { word: IDLE_WORD, arg: undefined };
  const primitives = { ...simRobot.primitives };
  for (const p of PRIMITIVES) {
    if (!p.action) continue;
    const word = wordIndex(p.name);
    primitives[p.name] = (arg) => {
      intent.word = word;
      intent.arg = arg;
      return intent; // an answer still to come: the loop yields it to the arena
    };
  }
  return {
    primitives: checkPrimitiveMap(primitives, 'an arena robot'),
    idle() {
      intent.word = IDLE_WORD;
      intent.arg = undefined;
      return intent;
    },
    visits: simRobot.visits,
    markVisit: simRobot.markVisit,
    afterStep: simRobot.afterStep,
    finished: simRobot.finished,
  };
}

/**
 * Runs the robots for the step budget.
 * @param {{arena, profile?, robots: Array<{program, name?, colour?, start?}>, steps?, seed?, omega?, trace?}} options
 * @returns {{robots: object[], visits: {width, height, counts}}} per robot: name, colour, start and
 *   the fields of runEpisode's result (counters, fitness, visits, path, frames); visits: all robots' together
 */
function runRobots({ arena: arenaIn, profile = makeProfile(), robots, trace = false, ...rest }) {
  const { steps, seed, omega } = normaliseOptions(rest);
  const arena = resolveArena(arenaIn);
  const list = normaliseRobots(arena, profile, robots);
  const members = list.map((r) => {
    const world = worldOf(arena, profile, r, seed);
    const sim = createSimRobot(world);
    const compiled = compiledOf(r.program);
    sim.prepare(compiled, { trace, path: true });
    const robot = createArenaRobot(sim);
    return { ...r, world, sim, compiled, run: createRun(compiled, robot, { steps, seed, omega }), intent: undefined };
  });
  const radius = profile.bodyRadiusCm;
  const placeOthers = createOthersPlacer(members.map((m) => m.world), radius);

  placeOthers();
  for (const m of members) m.intent = runSteps(m.run);
  for (;;) {
    const pending = members.filter((m) => m.intent !== undefined);
    if (pending.length === 0) break;
    const answers = performTogether(pending, radius);
    placeOthers();
    pending.forEach((m, k) => { m.intent = runSteps(m.run, answers[k]); });
  }

  const results = members.map((m) => ({
    name: m.name,
    colour: m.colour,
    start: { x: m.start.x, y: m.start.y, heading: m.start.heading || 0 },
    ...episodeResult(m.world, m.sim, runResult(m.run), { steps, omega, path: true }),
  }));
  const { width, height } = members[0].world.visits;
  const combined = new Array(width * height).fill(0);
  for (const m of members) m.world.visits.counts.forEach((c, i) => { combined[i] += c; });
  return { robots: results, visits: { width, height, counts: combined } };
}

/**
 * Performs one step of every pending robot at once and returns each one's answer (bumped).
 * Turns and still actions first (they move no body); then every move sweeps against the others
 * where they stand; then moves that would still meet are undone, both bumpers pressed.
 */
function performTogether(pending, radius) {
  const answers = pending.map((m) => {
    const { word, arg } = m.intent;
    return MOVE_WORDS.has(word) ? null : actOf(m.sim)(word, arg);
  });
  const movers = [];
  pending.forEach((m, k) => {
    if (answers[k] !== null) return;
    const { word, arg } = m.intent;
    const before = m.world.pose;
    const saved = m.world.saveMotion();
    answers[k] = actOf(m.sim)(word, arg);
    movers.push({ m, k, word, saved, before, after: m.world.pose });
  });
  const undone = meetingMoves(movers, 2 * radius - OVERLAP_CM);
  for (const mover of undone) {
    mover.m.world.restoreMotion(mover.saved);
    const pressed = mover.word !== BACKWARD; // going forwards, the bumper met the other robot
    mover.m.sim.feel(pressed);
    answers[mover.k] = pressed;
  }
  return answers;
}

module.exports = { runRobots, createArenaRobot, MAX_ROBOTS, ROBOT_COLOURS };
