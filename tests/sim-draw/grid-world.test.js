'use strict';
const { drawScene } = require('../../sim/draw');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { DEFAULTS } = require('../../sim/draw/arena-layer');
const { heatmapColour } = require('../../sim/draw/colour-map');
const { HEATMAP_ALPHA } = require('../../sim/draw/heatmap-layer');
const { makeCanvas, pixelAt, near, blend, visitsWith } = require('./canvas-probe');

const CELL = 40; // px per cell
const WHITE = [255, 255, 255];
const TABLE = DEFAULT_PROFILE.colourTable;

const arena = {
  format: 'evobot-arena',
  version: 1,
  name: 'tiny-grid',
  kind: 'grid',
  width: 6,
  height: 4,
  cellSize: 10,
  grid: ['#F..F.', '#.S..G', '#E....', '######'],
  start: [{ x: 2, y: 1, heading: 0 }],
};
// Right, right, up onto the food at (4, 0), back down, then west: the agent ends on (3, 1).
const path = [[2, 1, 0], [3, 1, 0], [4, 1, 90], [4, 0, 90], [4, 1, 270], [3, 1, 180]];

function draw(options) {
  const { ctx } = makeCanvas(6 * CELL, 4 * CELL);
  drawScene(ctx, { arena, scale: CELL, ...options });
  return (x, y) => pixelAt(ctx, x, y);
}

describe('grid worlds', () => {
  const probe = draw({ result: { path, visits: visitsWith(6, 4, { '2,1': 1, '3,1': 2, '4,1': 2, '4,0': 1 }) } });

  test('walls fill their cells', () => expect(near(probe(20, 20), TABLE.green)).toBe(true));
  test('wall cells meet without seams', () => expect(near(probe(CELL - 0.5, 2 * CELL + 20), TABLE.green)).toBe(true));
  test('the goal cell is yellow', () => expect(near(probe(5 * CELL + 4, CELL + 4), TABLE.yellow)).toBe(true));
  test('the entrance is marked', () => expect(near(probe(CELL + 4, 2 * CELL + 4), DEFAULTS.entrance)).toBe(true));
  test('food not yet eaten is a filled dot', () => expect(near(probe(CELL + 12, 20), DEFAULTS.food)).toBe(true));
  test('food the path walked over is eaten: an empty ring', () => expect(near(probe(4 * CELL + 12, 20), DEFAULTS.food, 30)).toBe(false));

  test('visited cells are tinted by their counts, off the trail', () => {
    expect(near(probe(2 * CELL + 20, CELL + 5), blend(heatmapColour(Math.log(2) / Math.log(3)), WHITE, HEATMAP_ALPHA))).toBe(true);
    expect(near(probe(1 * CELL + 20, CELL + 20), WHITE)).toBe(true);
  });

  test('the agent stands in the middle of its cell, path x = column and y = row', () => {
    const at = probe(3 * CELL + 20, CELL + 20);
    expect(near(at, WHITE, 30)).toBe(false);
  });

  test('sensors: the ray counts whole cells to the wall face, the cell ahead is outlined', () => {
    // At (2, 1) facing west: one free cell, then the wall in column 0 (10 cm at 10 cm a cell).
    const frame = { x: 2, y: 1, heading: 180, distanceCm: 10, colour: { r: 255, g: 255, b: 255 }, bump: false, step: 0 };
    const sensed = draw({ frame, show: { trail: false, heatmap: false } });
    const RAY = [0x15, 0x65, 0xc0];
    expect(near(sensed(1.4 * CELL, 1.5 * CELL), RAY)).toBe(true);
    expect(near(sensed(0.5 * CELL, 1.5 * CELL), TABLE.green)).toBe(true); // stops at the wall
    const edge = [];
    for (let x = CELL + 2; x < 2 * CELL - 2; x += 1) edge.push(near(sensed(x, CELL + 1), RAY, 10));
    expect(edge.filter(Boolean).length).toBeGreaterThan(10); // dashed, so not every pixel
    expect(edge.every(Boolean)).toBe(false);
  });

  test('eaten food is counted up to the replayed frame only', () => {
    const early = draw({ result: { path }, frame: { x: 4, y: 1, heading: 90, step: 2 }, show: { trail: false } });
    expect(near(early(4 * CELL + 12, 20), DEFAULTS.food)).toBe(true);
  });
});
