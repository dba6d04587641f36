'use strict';
const { directionMarks, trailRuns } = require('../../sim/draw/trail-layer');
const { createTransform } = require('../../sim/draw/transform');

const arena = { kind: 'continuous', width: 200, height: 200 };
const transform = createTransform({ scale: 2 });
const marksOf = (path, spacing = 40) => directionMarks(trailRuns(arena, path), transform, spacing);

describe('trail direction marks', () => {
  test('one every spacing px of travel, the first half a spacing in, pointing the way travelled', () => {
    const marks = marksOf([[10, 10, 0], [110, 10, 0]]); // 200 px east
    expect(marks.map((m) => m.x)).toEqual([40, 80, 120, 160, 200]);
    for (const m of marks) expect([m.dx, m.dy, m.y]).toEqual([1, 0, 20]);
    const back = marksOf([[110, 10, 180], [10, 10, 180]]);
    expect(back.every((m) => m.dx === -1)).toBe(true);
  });

  test('travel carries over from one segment to the next', () => {
    const path = Array.from({ length: 10 }, (_, i) => [10 + 5 * i, 10, 0]); // nine 10 px steps
    const marks = marksOf(path);
    expect(marks.map((m) => m.x)).toEqual([40, 80]);
  });

  test('turning on the spot adds no marks', () => {
    expect(marksOf([[50, 50, 0], [50, 50, 90], [50, 50, 180], [50, 50, 270]])).toEqual([]);
  });

  test('a loop driven three times is marked as often as a loop driven once', () => {
    const lap = [[20, 20, 0], [80, 20, 270], [80, 80, 180], [20, 80, 90]];
    const once = marksOf([...lap, lap[0]]);
    const thrice = marksOf([...lap, ...lap, ...lap, lap[0]]);
    expect(once.length).toBeGreaterThan(3);
    expect(thrice.length).toBe(once.length);
  });
});
