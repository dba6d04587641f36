'use strict';
const { drawLegend, legendTicks, resultCounters } = require('../../sim/draw/legend');
const { heatmapColour } = require('../../sim/draw/colour-map');
const { makeCanvas, pixelAt, near } = require('./canvas-probe');

describe('legendTicks', () => {
  test('runs from 1 to the maximum, increasing', () => {
    const ticks = legendTicks(347, 'log', 6);
    expect(ticks[0]).toBe(1);
    expect(ticks[ticks.length - 1]).toBe(347);
    for (let i = 1; i < ticks.length; i += 1) expect(ticks[i]).toBeGreaterThan(ticks[i - 1]);
    expect(ticks.length).toBeLessThanOrEqual(7);
  });

  test('an empty grid has no ticks; a grid of ones has just 1', () => {
    expect(legendTicks(0, 'log', 6)).toEqual([]);
    expect(legendTicks(1, 'log', 6)).toEqual([1]);
  });

  test('linear ticks are spread evenly enough to read', () => {
    expect(legendTicks(100, 'linear', 5)).toEqual([1, 20, 40, 60, 80, 100]);
    expect(legendTicks(7, 'linear', 5)).toEqual([1, 4, 7]);
  });
});

describe('resultCounters', () => {
  const result = { steps: 300, moves: 120, turns: 80, bumps: 3, foodEaten: 12, goalReached: true, fitness: { maze: 41 } };

  test('a maze run shows the goal and the maze fitness, not food', () => {
    const arena = { kind: 'continuous', goal: { shape: 'rect', x: 0, y: 0, w: 1, h: 1 } };
    expect(resultCounters(result, arena)).toEqual([
      ['steps', 300], ['moves', 120], ['turns', 80], ['bumps', 3], ['goal reached', 'yes'], ['maze fitness', 41],
    ]);
  });

  test('a trail world shows the food eaten', () => {
    const arena = { kind: 'grid', grid: ['FFFFFFFF', 'FFFF..FF'] }; // 14 food cells
    expect(resultCounters(result, arena)).toContainEqual(['food eaten', '12 of 14']);
    expect(resultCounters(result, arena).map(([label]) => label)).not.toContain('goal reached');
    expect(resultCounters(result, arena).map(([label]) => label)).not.toContain('maze fitness');
  });
});

describe('drawLegend', () => {
  test('the colour bar runs from the bottom to the top colour of the scale', () => {
    const { ctx } = makeCanvas(420, 80);
    const box = { x: 10, y: 10, width: 400, height: 60 };
    drawLegend(ctx, box, { maxCount: 120 });
    const fontPx = 60 / 4.2;
    const barY = box.y + fontPx * 2.2;
    const barLeft = box.x + fontPx * 5.5;
    const barRight = box.x + box.width - fontPx;
    expect(near(pixelAt(ctx, barLeft + 3, barY), heatmapColour(0.01), 8)).toBe(true);
    expect(near(pixelAt(ctx, barRight - 3, barY), heatmapColour(0.99), 8)).toBe(true);
  });

  test('with no visits the colour bar is left out', () => {
    const { ctx } = makeCanvas(420, 80);
    drawLegend(ctx, { x: 10, y: 10, width: 400, height: 60 }, { maxCount: 0 });
    expect(pixelAt(ctx, 200, 40)[3]).toBe(0);
  });
});
