'use strict';
const { renderThumbnail } = require('../../sim/draw');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { TRAIL_COLOUR } = require('../../sim/draw/trail-layer');
const { makeCanvas, pixelAt, near, testArena } = require('./canvas-probe');

const TABLE = DEFAULT_PROFILE.colourTable;
const trailRgb = [1, 3, 5].map((i) => parseInt(TRAIL_COLOUR.slice(i, i + 2), 16));

describe('renderThumbnail', () => {
  test('fits the arena into its square at the given place and touches nothing else', () => {
    const { ctx } = makeCanvas(120, 120);
    const transform = renderThumbnail(ctx, testArena(), { size: 100, x: 10, y: 10 });
    // 100×50 cm into a 98 px square (1 px margin): 0.98 px per cm, centred vertically.
    expect(transform.scale).toBeCloseTo(0.98, 10);
    const goal = transform.worldToCanvas(84, 34);
    expect(near(pixelAt(ctx, goal.x, goal.y), TABLE.yellow)).toBe(true);
    expect(pixelAt(ctx, 5, 5)[3]).toBe(0);
    expect(pixelAt(ctx, 60, 20)[3]).toBe(0); // above the letterboxed arena
  });

  test('a gallery card shows the trail of a result', () => {
    const { ctx } = makeCanvas(200, 200);
    const path = [[10, 25, 0], [45, 25, 0]];
    const transform = renderThumbnail(ctx, testArena(), { size: 200, result: { path } });
    const middle = transform.worldToCanvas(30, 25);
    expect(near(pixelAt(ctx, middle.x, middle.y), trailRgb, 6)).toBe(true);
  });
});
