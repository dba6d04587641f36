'use strict';
// Issue 15, point 3: arenas the validator accepts must be arenas the simulator can hold. Each
// bound (sim/limits.js) is refused with the field and the limit; the largest accepted arena runs.
const { validateArena } = require('../../sim/arenas');
const { runEpisode } = require('../../sim/episode');
const { ARENA } = require('../../sim/limits');
const lang = require('../../lang');

function minimal(overrides = {}) {
  return {
    format: 'evobot-arena', version: 1, name: 'big', kind: 'continuous', width: 100, height: 80, cellSize: 10,
    start: [{ x: 50, y: 40, heading: 0 }], ...overrides,
  };
}

function problemOf(doc) {
  try {
    validateArena(doc, 'big.json');
  } catch (err) {
    expect(err.userFacing).toBe(true);
    return err.message;
  }
  throw new Error('expected the arena to be refused');
}

const hex = (i) => `#${i.toString(16).padStart(6, '0')}`;
const squares = (n, colourOf) => Array.from({ length: n }, (_, i) => ({ shape: 'rect', x: i % 100, y: 0, w: 1, h: 1, colour: colourOf(i) }));

test.each([
  [{ width: 1e7 }, 'big.json: width: expected at most 1000, got 10000000'],
  [{ width: 1e9 }, 'big.json: width: expected at most 1000, got 1000000000'],
  [{ height: 1001 }, 'big.json: height: expected at most 1000, got 1001'],
  [{ cellSize: 1e-6 }, 'big.json: cellSize: expected at least 1, got 0.000001'],
  [{ cellSize: 5000 }, 'big.json: cellSize: expected at most 1000, got 5000'],
  [{ walls: [{ shape: 'rect', x: 1e300, y: 0, w: 1, h: 1 }] }, 'big.json: walls[0].x: expected at most 100000, got 1e+300'],
  [{ walls: [{ shape: 'rect', x: 0, y: 0, w: 1e9, h: 1 }] }, 'big.json: walls[0].w: expected at most 100000, got 1000000000'],
  [{ start: [{ x: 1, y: 1, heading: 1e300 }] }, 'big.json: start[0].heading: expected at most 3600'],
  [{ regions: squares(256, hex) }, 'big.json: expected at most 255 different colours, got 257'],
  [{ walls: squares(1001, () => 'green') }, 'big.json: expected at most 1000 shapes (regions, walls, obstacles and goal), got 1001'],
  [{ start: Array.from({ length: 1001 }, () => ({ x: 1, y: 1 })) }, 'big.json: start: expected at most 1000 start poses, got 1001'],
  [{ kind: 'grid', width: 501, height: 1, grid: ['.'.repeat(501)], start: [{ x: 0, y: 0 }] }, 'big.json: width: expected at most 500, got 501'],
])('%j is refused', (overrides, message) => {
  expect(problemOf(minimal(overrides))).toContain(message.replace(/, got$/, ''));
});

test('polygon points are counted over the whole arena', () => {
  const polygon = (n) => ({ shape: 'polygon', points: Array.from({ length: n }, (_, i) => [50 + 40 * Math.cos(i), 40 + 30 * Math.sin(i)]) });
  expect(problemOf(minimal({ regions: [polygon(6000), polygon(5000)] }))).toBe('big.json: expected at most 10000 polygon points in all, got 11000');
});

test('the largest arena accepted runs: 10 m square, 1 cm cells, 255 colours, 1000 shapes', () => {
  const colours = Array.from({ length: 254 }, (_, i) => hex(i + 1)); // and the white floor
  const arena = validateArena(minimal({
    width: ARENA.maxSideCm, height: ARENA.maxSideCm, cellSize: ARENA.minCellSizeCm,
    regions: squares(ARENA.maxShapes, (i) => colours[i % colours.length]),
    start: [{ x: 500, y: 500, heading: 0 }],
  }), 'big.json');
  const result = runEpisode({ program: lang.parse('repeat 3 [ forward ]'), arena, steps: 3 });
  expect(result.visits.counts).toHaveLength(1000 * 1000);
  expect(result.moves).toBe(3);
});

test('the largest grid accepted runs', () => {
  const side = ARENA.maxGridSide;
  const arena = validateArena(minimal({ kind: 'grid', width: side, height: side, grid: Array.from({ length: side }, () => '.'.repeat(side)), start: [{ x: 0, y: 0 }] }));
  expect(runEpisode({ program: lang.parse('forward'), arena, steps: 5 }).moves).toBe(5);
});
