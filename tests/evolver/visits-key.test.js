'use strict';
// visitsKey folds each run of unvisited cells into one multiplication: it must stay exactly
// FNV-1a over every count (the galleries keep one program per key).
const { visitsKey } = require('../../evolver/top');
const { createRandom } = require('../../evolver/random');

function plainFnv({ width, height, counts }) {
  let h = 0x811c9dc5;
  for (let i = 0; i < counts.length; i++) {
    h ^= counts[i];
    h = Math.imul(h, 0x01000193);
  }
  return `${width}x${height}:${(h >>> 0).toString(36)}`;
}

test('the same key as FNV-1a over every count, for sparse, dense, empty and huge-count grids', () => {
  const random = createRandom(9);
  const grids = [];
  for (const [width, height] of [[1, 1], [32, 32], [47, 47], [200, 150]]) {
    for (const share of [0, 0.01, 0.05, 0.5, 1]) {
      const counts = new Uint32Array(width * height);
      for (let i = 0; i < counts.length; i++) if (random.next() < share) counts[i] = 1 + random.int(random.next() < 0.1 ? 2 ** 32 - 1 : 50);
      grids.push({ width, height, counts });
      grids.push({ width, height, counts: Array.from(counts) });
    }
  }
  for (const grid of grids) expect(visitsKey(grid)).toBe(plainFnv(grid));
  expect(new Set(grids.map(visitsKey)).size).toBeGreaterThan(grids.length / 2 - 4);
});
