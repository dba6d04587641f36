'use strict';
const { getArena, validateArena } = require('../../sim/arenas');
const { createWorld } = require('../../sim/world');

function tinyGrid(rows, wrap = false) {
  return validateArena({
    format: 'evobot-arena', version: 1, name: 'tiny', kind: 'grid', width: rows[0].length, height: rows.length,
    cellSize: 10, wrap, grid: rows, start: [{ x: 1, y: 1, heading: 0 }],
  }, 'tiny.json');
}

describe('grid world', () => {
  test('left is a true left: from east to north, row − 1', () => {
    const world = createWorld(tinyGrid(['...', '...', '...']));
    world.rotate(90);
    expect(world.pose.heading).toBe(90);
    world.advance(5);
    expect(world.pose).toEqual({ x: 1, y: 0, heading: 90 });
  });

  test('a wall blocks and bumps; the open edge of a non-wrapping grid too', () => {
    const world = createWorld(tinyGrid(['...', '..#', '...']));
    expect(world.bumped()).toBe(true);
    expect(world.distanceCm()).toBe(0);
    expect(world.advance(5)).toEqual({ moved: 0, bumped: true });
    world.rotate(180);
    expect(world.distanceCm()).toBe(10);
    world.advance(5);
    expect(world.advance(5).bumped).toBe(true);
    expect(world.pose.x).toBe(0);
  });

  test('toroidal grids wrap; moving onto food eats it; food-ahead looks one cell ahead', () => {
    const world = createWorld(tinyGrid(['...', '..F', '...'], true));
    expect(world.foodAhead()).toBe(true);
    world.advance(5);
    expect(world.foodEaten()).toBe(1);
    expect(world.foodAhead()).toBe(false); // eaten; the cell ahead (wrapped to column 0) is empty
    world.advance(5);
    expect(world.pose.x).toBe(0);
    expect(world.foodLeft()).toBe(0);
  });

  test('turns round to multiples of 90°', () => {
    const world = createWorld(tinyGrid(['...', '...', '...']));
    world.rotate(75);
    expect(world.pose.heading).toBe(90);
    world.rotate(-30);
    expect(world.pose.heading).toBe(90);
    world.rotate(-135); // −1.5 quarter turns round away from zero: −2
    expect(world.pose.heading).toBe(270);
  });

  test('Santa Fe: food ahead at the start, 89 to eat; reset restores it', () => {
    const world = createWorld(getArena('santa-fe'));
    expect(world.foodAhead()).toBe(true);
    world.advance(5);
    expect(world.foodEaten()).toBe(1);
    world.reset();
    expect(world.foodEaten()).toBe(0);
    expect(world.foodLeft()).toBe(89);
  });

  test('Hampton Court: the goal cell is reached only in the centre', () => {
    const world = createWorld(getArena('hampton-court'));
    expect(world.goalReached()).toBe(false);
    world.pose = { x: 19, y: 14, heading: 0 };
    expect(world.goalReached()).toBe(true);
  });
});
