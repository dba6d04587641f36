'use strict';
const { runEpisode, createEvaluator } = require('../../sim/episode');
const { validateArena } = require('../../sim/arenas');
const { example, kozaAnt, THESIS_PROGRAMS, lang } = require('./programs');

const MAZES = ['maze1', 'maze2', 'maze3'];
const parse = (text) => lang.parse(text);

function sum(list) {
  return list.reduce((a, b) => a + b, 0);
}

describe('the thesis programs in every maze', () => {
  for (const name of THESIS_PROGRAMS) {
    test.each(MAZES)(`${name} runs in %s with consistent counters`, (arena) => {
      const r = runEpisode({ program: example(name), arena, steps: 600 });
      expect(r.steps).toBeGreaterThan(0);
      expect(r.steps).toBeLessThanOrEqual(600);
      expect(r.path).toHaveLength(r.steps + 1);
      expect(sum(r.visits.counts)).toBe(r.steps); // one visit per step, to the cell the robot ends in
      expect(r.moves + r.turns).toBeLessThanOrEqual(r.steps);
      expect(r.bumps).toBeLessThanOrEqual(r.moves);
      expect(r.obstaclesDetected).toBeLessThanOrEqual(r.steps);
      expect(r.steps < 600).toBe(r.goalReached); // only the goal ends a maze episode early
    });
  }

  test.each([[1, 149], [2, 298], [3, 326]])('the Maze %i solution reaches its own goal (in %i steps)', (n, steps) => {
    const r = runEpisode({ program: example(`maze${n}-solution`), arena: `maze${n}`, steps: 600 });
    expect(r).toMatchObject({ goalReached: true, steps });
    expect(r.fitness.maze).toBe((600 - steps) - 5 * r.obstaclesDetected + 5000 - 2 * r.turns);
  });

  test('Maze I is solved within the default 300-step budget', () => {
    expect(runEpisode({ program: example('maze1-solution'), arena: 'maze1' }).goalReached).toBe(true);
  });
});

describe('visits', () => {
  // markVisit recomputes the cell only when the position changed (not on a turn in place): whole and fractional cell sizes.
  test.each([5, 2.5, 3.3, 7.77])('each step visits the cell under the body after it (cell size %p cm)', (cellSize) => {
    const { getArena } = require('../../sim/arenas');
    const arena = validateArena({ ...getArena('colour'), name: 'cells', cellSize });
    for (const program of ['listing-5-5', 'listing-5-7', 'subsumption-roamer']) {
      const r = runEpisode({ program: example(program), arena, steps: 400, seed: 1, cycleDetection: false });
      const expected = new Array(r.visits.counts.length).fill(0);
      const cellOf = (v, n) => Math.min(n - 1, Math.max(0, Math.floor(v / cellSize)));
      for (const [x, y] of r.path.slice(1)) expected[cellOf(y, r.visits.height) * r.visits.width + cellOf(x, r.visits.width)] += 1;
      expect(r.visits.counts).toEqual(expected);
    }
  });
});

describe('counters', () => {
  test('obstacles detected counts steps on which obstacle-ahead? answered true, once per step', () => {
    const once = runEpisode({ program: parse('ifelse obstacle-ahead? [ right ] [ forward ]'), arena: 'maze1', steps: 200 });
    const twice = runEpisode({
      program: parse('ifelse obstacle-ahead? [ if obstacle-ahead? [ right ] ] [ forward ]'), arena: 'maze1', steps: 200,
    });
    expect(once.obstaclesDetected).toBeGreaterThan(0);
    expect(once.obstaclesDetected).toBe(once.turns); // it turns exactly when it saw an obstacle
    expect(twice.obstaclesDetected).toBe(once.obstaclesDetected);
  });

  test('a robot driving into a wall bumps on every blocked move', () => {
    const r = runEpisode({ program: parse('forward'), arena: 'colour', steps: 100 });
    expect(r.moves).toBe(100);
    // from x = 120 to the wall at 240 − 8: 22 free steps, the 23rd stops short, then it only bumps
    expect(r.bumps).toBe(100 - 22);
    expect(r.path[100][0]).toBeCloseTo(232, 1);
  });

  test('turns count turn actions whatever their angle; wait and beep only cost a step', () => {
    const r = runEpisode({ program: parse('left 5 right 170 turn-around wait 100 beep'), arena: 'colour', steps: 50 });
    expect(r).toMatchObject({ turns: 30, moves: 0, steps: 50 });
  });
});

describe('Santa Fe trail (the grid world)', () => {
  test("Koza's ant eats all 89 food at step 545, and 88 by step 544", () => {
    const full = runEpisode({ program: kozaAnt(), arena: 'santa-fe', steps: 600 });
    expect(full).toMatchObject({ foodEaten: 89, steps: 545 }); // all food eaten ends the episode
    expect(runEpisode({ program: kozaAnt(), arena: 'santa-fe', steps: 544 }).foodEaten).toBe(88);
  });

  test('Hampton Court: the entrance faces north into the maze', () => {
    const r = runEpisode({ program: parse('forward'), arena: 'hampton-court', steps: 3 });
    expect(r.path.map((p) => p[1])).toEqual([22, 21, 21, 21]);
    expect(r.bumps).toBe(2);
  });
});

describe('cycle detection changes nothing but the speed', () => {
  const cases = [
    ['maze1-solution', 'maze2'], ['maze2-solution', 'maze1'], ['maze3-solution', 'maze1'],
    ['listing-5-5', 'maze2'], ['listing-5-7', 'maze1'], ['santa-fe-ant', 'colour'], ['subsumption-roamer', 'line'],
    ['line-follower', 'line'], ['subsumption-roamer', 'maze1'], ['santa-fe-ant', 'maze3'],
  ];
  test.each(cases)('%s in %s: extrapolated result equals the step-by-step one', (name, arena) => {
    const fast = runEpisode({ program: example(name), arena, steps: 1000, trace: true });
    const slow = runEpisode({ program: example(name), arena, steps: 1000, cycleDetection: false, trace: true });
    // Bit-identical, frames included (JSON keeps every digit of every coordinate).
    expect(JSON.stringify(fast)).toBe(JSON.stringify(slow));
  });

  test('the detector fires on these cases (so the comparison above tests something)', () => {
    const fired = cases.filter(([name, arena]) => {
      const observe = {};
      runEpisode({ program: example(name), arena, steps: 1000, observe });
      return observe.cycle !== undefined;
    });
    expect(fired.length).toBeGreaterThanOrEqual(4);
  });

  test('a robot shuttling back and forth is periodic with period 2', () => {
    const observe = {};
    const fast = runEpisode({ program: parse('forward backward'), arena: 'colour', steps: 300, observe });
    expect(observe.cycle.period).toBe(2);
    expect(fast).toEqual(runEpisode({ program: parse('forward backward'), arena: 'colour', steps: 300, cycleDetection: false }));
  });

  test("Brent's schedule, the same in the general loop and the grid ant's: the state saved after steps 1, 3, 7, 15, …", () => {
    const { savesStateAfter } = require('../../sim/run-program');
    expect(Array.from({ length: 64 }, (_, i) => i + 1).filter(savesStateAfter)).toEqual([1, 3, 7, 15, 31, 63]);
    // A spin of period 8 repeats the state saved after step 7 at step 15; a grid ant's spin of
    // period 4 (the fast path) the one saved after step 3 at step 7.
    const spin = {};
    runEpisode({ program: parse('left 45'), arena: 'colour', steps: 300, observe: spin });
    expect(spin.cycle).toEqual({ at: 15, period: 8 });
    const ant = {};
    createEvaluator({ arena: 'santa-fe', steps: 300, observe: ant })(parse('right'));
    expect(ant.cycle).toEqual({ at: 7, period: 4 });
  });

  test('random draws keep the detector off: a random walk is simulated step by step', () => {
    const observe = {};
    const program = parse('ifelse random 2 = 0 [ left ] [ right ]');
    const fast = runEpisode({ program, arena: 'colour', steps: 300, seed: 4, observe });
    expect(observe.cycle).toBeUndefined();
    expect(fast).toEqual(runEpisode({ program, arena: 'colour', steps: 300, seed: 4, cycleDetection: false }));
  });

  test('on a grid world with food the detector waits until eating stops', () => {
    const program = parse('ifelse food-ahead? [ forward ] [ right ]');
    const observe = {};
    const fast = runEpisode({ program, arena: 'santa-fe', steps: 600, observe });
    expect(fast).toEqual(runEpisode({ program, arena: 'santa-fe', steps: 600, cycleDetection: false }));
    expect(observe.cycle).toBeDefined();
    expect(fast.foodEaten).toBeGreaterThan(0);
  });
});

describe('trace frames replay the same computation', () => {
  test('one frame per step, each at the pose the path records', () => {
    // In Maze I listing 5.7 soon pushes against a wall patch (bumps in the frames).
    const r = runEpisode({ program: example('listing-5-7'), arena: 'maze1', steps: 120, trace: true });
    expect(r.frames).toHaveLength(120);
    r.frames.forEach((frame, i) => {
      expect(frame.step).toBe(i + 1);
      expect([frame.x, frame.y, frame.heading]).toEqual(r.path[i + 1]);
    });
    expect(r.frames[0]).toMatchObject({ action: 'forward', loc: { line: 4, col: 1 } });
    expect(r.frames.some((f) => f.bump)).toBe(true);
    const untraced = runEpisode({ program: example('listing-5-7'), arena: 'maze1', steps: 120 });
    delete r.frames;
    expect(r).toEqual(untraced);
  });
});

describe('episode ends and start poses', () => {
  test('reaching the goal ends the episode and earns the 5000 bonus', () => {
    const arena = validateArena({
      format: 'evobot-arena', version: 1, name: 'strip', kind: 'continuous', width: 100, height: 30, cellSize: 10,
      boundary: { colour: 'red' }, goal: { shape: 'rect', x: 60, y: 0, w: 40, h: 30 }, start: [{ x: 20, y: 15, heading: 0 }],
    });
    const r = runEpisode({ program: parse('forward'), arena, steps: 300 });
    // A step is 143 whole wheel degrees, 4.992 cm: 20 + 8 steps = 59.93, the 9th enters at 60.
    expect(r).toMatchObject({ goalReached: true, steps: 9, moves: 9 });
    expect(r.fitness.maze).toBe(300 - 9 + 5000);
  });

  test('seeds pick among several start poses', () => {
    const starts = [0, 1, 2, 3].map((seed) => runEpisode({ program: parse('stop'), arena: 'colour', steps: 1, seed }).path[0]);
    expect(new Set(starts.map(String)).size).toBe(4);
  });

  test('bad options are refused clearly', () => {
    expect(() => runEpisode({ program: parse('forward'), arena: 'colour', steps: -1 })).toThrow(/steps must be/);
    expect(() => runEpisode({ program: parse('forward'), arena: 'colour', omega: 0 })).toThrow(/omega must be/);
  });
});

describe('the evaluator (evolver fast path)', () => {
  test('gives what runEpisode gives, without the path, however often the world is reused', () => {
    const evaluate = createEvaluator({ arena: 'colour', steps: 300, seed: 1 });
    const names = ['listing-5-5', 'listing-5-7', 'subsumption-roamer', 'listing-5-5'];
    for (const name of names) {
      const expected = runEpisode({ program: example(name), arena: 'colour', steps: 300, seed: 1 });
      delete expected.path;
      const got = evaluate(lang.compile(example(name)));
      expect({ ...got, visits: { ...got.visits, counts: Array.from(got.visits.counts) } }).toEqual(expected);
    }
  });

  test('resets food between evaluations on grid worlds', () => {
    const evaluate = createEvaluator({ arena: 'santa-fe', steps: 600 });
    expect(evaluate(kozaAnt()).foodEaten).toBe(89);
    expect(evaluate(kozaAnt()).foodEaten).toBe(89);
  });
});

describe('the line track', () => {
  test('the example line follower goes round the loop and stays near the line', () => {
    const r = runEpisode({ program: example('line-follower'), arena: 'line', steps: 600 });
    const xs = r.path.map((p) => p[0]);
    const ys = r.path.map((p) => p[1]);
    expect(Math.max(...xs) - Math.min(...xs)).toBeGreaterThan(180); // the loop is 200 × 120 cm
    expect(Math.max(...ys) - Math.min(...ys)).toBeGreaterThan(100);
    // The line runs 30..230 × 30..150; the body centre stays within a body length of it.
    const offLine = (x, y) => Math.min(Math.abs(x - 30), Math.abs(x - 230), Math.abs(y - 30), Math.abs(y - 150));
    expect(Math.max(...r.path.map(([x, y]) => offLine(x, y)))).toBeLessThan(16);
    expect(r.bumps).toBe(0);
  });
});
