'use strict';
// What the same-outcome tests play (tests/nxt/same-outcome*.test.js): every example and seeded
// random programs that move, turn, bump and look, in each maze, and what "the same" compares.
const fs = require('fs');
const path = require('path');
const lang = require('../../../lang');
const { runEpisode } = require('../../../sim/episode');
const { randomProgram } = require('../../../lang/testing/random-ast');

const EXAMPLES = path.join(__dirname, '../../../examples');
const ARENAS = ['maze1', 'maze2', 'maze3'];
// Maze III's solution reaches its goal at step 326: that maze gets a 400-step budget.
const stepsIn = (arena) => (arena === 'maze3' ? 400 : 300);
// The seeds were picked before the Table 3.1 words and colour-number existed: drawing without them keeps those programs
// (tests/nxt/table-3-1.test.js runs programs that use them).
const RANDOM_SEEDS = [27, 47, 59];
const LATER_WORDS = ['terminate', 'heading', 'tacho', 'error?', 'colour-number'];

const programs = [
  ...fs.readdirSync(EXAMPLES).filter((f) => f.endsWith('.txt')).sort()
    .map((f) => [f, lang.parse(fs.readFileSync(path.join(EXAMPLES, f), 'utf8'), { source: f })]),
  ...RANDOM_SEEDS.map((seed) => [`randomProgram(${seed})`, randomProgram(seed, { without: LATER_WORDS })]),
];

/** The counters `evobot run` and a tethered run must share. */
const counters = ({ goalReached, steps, moves, turns, obstaclesDetected, bumps, fitness }) =>
  ({ goalReached, steps, moves, turns, obstaclesDetected, bumps, maze: fitness.maze });
const angleDiff = (a, b) => Math.abs(((a - b + 540) % 360) - 180);

// A real robot's body drifts from the simulator's by fractions of a millimetre per move: a run whose
// outcome turns on less than that is at a tie.
const TIE_CM = 0.05;

/** Whether the simulator's own outcome changes when the start pose moves by TIE_CM along x or y. */
function atTie(program, arena, outcome) {
  const [start] = arena.start;
  return [[TIE_CM, 0], [-TIE_CM, 0], [0, TIE_CM], [0, -TIE_CM]].some(([dx, dy]) => {
    const shifted = { ...arena, start: [{ ...start, x: start.x + dx, y: start.y + dy }] };
    const sim = runEpisode({ program, arena: shifted, steps: stepsIn(arena.name) });
    return JSON.stringify(counters(sim)) !== JSON.stringify(outcome);
  });
}

// The cell path: at every step, the 10 cm cell of the body centre. A realistic robot's body drifts
// from the simulator's by millimetres over a run (docs/nxt.md), and the mazes' 5 cm steps from cell
// centres put every other pose on a cell edge, so a cell within EDGE_CM of the simulator's centre
// counts as the same. DRIFT_CM / DRIFT_DEG: the start perturbations that show a run to be
// knife-edge (the simulator's own run leaves its cells or headings when its start moves or turns
// that much; a robot put on the start by hand is not placed better, and the realistic twin's body
// drifts by millimetres).
const EDGE_CM = 0.5;
const DRIFT_CM = 0.5;
const DRIFT_DEG = 0.2;
const SAME_HEADING_DEG = 1e-6; // the same whole spin degrees give the same float

const cellOf = (arena, x, y) => `${Math.floor(x / arena.cellSize)},${Math.floor(y / arena.cellSize)}`;

/**
 * The first step at which `path` (poses [x, y, heading] per step) is not in `reference`'s cells or
 * turns more than `headingDeg` from its heading, or null when it never does.
 */
function departure(arena, reference, path, headingDeg = SAME_HEADING_DEG) {
  for (let step = 0; step < Math.max(reference.length, path.length); step++) {
    const r = reference[step];
    const p = path[step];
    if (!r || !p) return step; // one run ended, the other went on
    const near = [[0, 0], [-1, -1], [-1, 1], [1, -1], [1, 1]].map(([a, b]) => cellOf(arena, r[0] + a * EDGE_CM, r[1] + b * EDGE_CM));
    if (!near.includes(cellOf(arena, p[0], p[1])) || angleDiff(p[2], r[2]) > headingDeg) return step;
  }
  return null;
}

/**
 * The first step at which the simulator's own run leaves its cells or headings when the start
 * moves by DRIFT_CM along x or y or turns by DRIFT_DEG (null: it never does): only up to there
 * can a real robot's path be expected to follow the simulator's.
 */
function knifeEdgeStep(program, arena, reference) {
  const [start] = arena.start;
  const shifts = [[DRIFT_CM, 0, 0], [-DRIFT_CM, 0, 0], [0, DRIFT_CM, 0], [0, -DRIFT_CM, 0], [0, 0, DRIFT_DEG], [0, 0, -DRIFT_DEG]];
  const steps = shifts.map(([dx, dy, dh]) => {
    const shifted = { ...arena, start: [{ ...start, x: start.x + dx, y: start.y + dy, heading: start.heading + dh }] };
    const run = runEpisode({ program, arena: shifted, steps: stepsIn(arena.name), cycleDetection: false });
    return departure(arena, reference.path, run.path, DRIFT_DEG + SAME_HEADING_DEG);
  }).filter((step) => step !== null);
  return steps.length ? Math.min(...steps) : null;
}

module.exports = { ARENAS, programs, stepsIn, counters, angleDiff, atTie, departure, knifeEdgeStep };
