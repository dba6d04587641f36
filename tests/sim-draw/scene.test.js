'use strict';
const { drawScene } = require('../../sim/draw');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { heatmapColour, countToUnit } = require('../../sim/draw/colour-map');
const { HEATMAP_ALPHA } = require('../../sim/draw/heatmap-layer');
const { makeCanvas, pixelAt, near, blend, testArena, visitsWith } = require('./canvas-probe');

const SCALE = 4; // px per cm: the 100×50 cm test arena becomes 400×200 px
const WHITE = [255, 255, 255];
const TABLE = DEFAULT_PROFILE.colourTable;
const TRAIL = [0xe8, 0x17, 0x5d];
const NO_ROBOT = { robot: false, sensors: false };

function draw(options) {
  const { ctx } = makeCanvas(400, 200);
  drawScene(ctx, { arena: testArena(), scale: SCALE, ...options });
  return (x, y) => pixelAt(ctx, x * SCALE, y * SCALE); // probe in world cm
}

describe('drawScene: the arena', () => {
  const probe = draw({ show: NO_ROBOT });

  test('bare floor keeps the floor colour', () => expect(near(probe(35, 10), WHITE)).toBe(true));
  test('the goal patch is yellow', () => expect(near(probe(82, 32), TABLE.yellow)).toBe(true));
  test('walls are their colour', () => expect(near(probe(52, 10), TABLE.green)).toBe(true));
  test('obstacles without a colour are grey', () => expect(near(probe(65, 33), TABLE.grey)).toBe(true));
  test('the boundary wall runs along the edge', () => expect(near(probe(0.25, 25), TABLE.red)).toBe(true));
  test('regions are drawn in order, later ones on top', () => {
    expect(near(probe(5, 45), TABLE.blue)).toBe(true);
    expect(near(probe(25, 45), TABLE.pink)).toBe(true);
  });

  test('show.grid draws faint lines on the visit-count cells', () => {
    const withGrid = draw({ show: { ...NO_ROBOT, grid: true } });
    const line = withGrid(10 + 0.5 / SCALE, 5);
    expect(near(line, WHITE, 10)).toBe(false);
    expect(line[0]).toBeGreaterThan(180); // faint, not black
    expect(near(withGrid(12.5, 5), WHITE)).toBe(true);
    expect(near(probe(10 + 0.5 / SCALE, 5), WHITE)).toBe(true);
  });

  test('"#rrggbb" colours and the floor field are honoured', () => {
    const { ctx } = makeCanvas(400, 200);
    drawScene(ctx, { arena: testArena({ floor: '#102030', regions: [] }), scale: SCALE, show: NO_ROBOT });
    expect(near(pixelAt(ctx, 140, 40), [0x10, 0x20, 0x30])).toBe(true);
  });

  test('an unknown colour is named in the error', () => {
    const { ctx } = makeCanvas(400, 200);
    const arena = testArena({ regions: [{ shape: 'rect', x: 0, y: 0, w: 5, h: 5, colour: 'mauve' }] });
    expect(() => drawScene(ctx, { arena, scale: SCALE })).toThrow('unknown colour "mauve"');
  });

  test('without a scale the scene fits the canvas', () => {
    const { ctx } = makeCanvas(200, 100);
    const { transform } = drawScene(ctx, { arena: testArena(), show: NO_ROBOT });
    expect(transform.scale).toBe(2);
    expect(near(pixelAt(ctx, 82 * 2, 32 * 2), TABLE.yellow)).toBe(true);
  });

  test('without a scale or a canvas to fit, it says what is missing', () => {
    expect(() => drawScene({}, { arena: testArena() })).toThrow('give a scale');
  });
});

describe('drawScene: heatmap', () => {
  const visits = visitsWith(10, 5, { '3,1': 100, '4,1': 1 });

  test('the busiest cell has the top colour of the scale over the floor', () => {
    const probe = draw({ result: { visits }, show: NO_ROBOT });
    expect(near(probe(35, 15), blend(heatmapColour(1), WHITE, HEATMAP_ALPHA))).toBe(true);
  });

  test('cells never visited stay clear', () => {
    const probe = draw({ result: { visits }, show: NO_ROBOT });
    expect(near(probe(35, 5), WHITE)).toBe(true);
    expect(near(probe(25, 15), WHITE)).toBe(true);
  });

  test('log scale by default, linear on request', () => {
    const logProbe = draw({ result: { visits }, show: NO_ROBOT });
    const linearProbe = draw({ result: { visits }, show: NO_ROBOT, heatmapScale: 'linear' });
    const expected = (scale) => blend(heatmapColour(countToUnit(1, 100, scale)), WHITE, HEATMAP_ALPHA);
    expect(near(logProbe(45, 15), expected('log'))).toBe(true);
    expect(near(linearProbe(45, 15), expected('linear'))).toBe(true);
    expect(near(logProbe(45, 15), linearProbe(45, 15), 10)).toBe(false);
  });

  test('the heatmap never covers a wall', () => {
    const probe = draw({ result: { visits: visitsWith(10, 5, { '5,0': 50 }) }, show: NO_ROBOT });
    expect(near(probe(52, 5), TABLE.green)).toBe(true);
  });

  test('the legend is never painted over the arena (it has a strip of its own)', () => {
    const withLegend = makeCanvas(400, 200).ctx;
    const without = makeCanvas(400, 200).ctx;
    drawScene(withLegend, { arena: testArena(), result: { visits }, scale: SCALE, show: { ...NO_ROBOT, legend: true } });
    drawScene(without, { arena: testArena(), result: { visits }, scale: SCALE, show: { ...NO_ROBOT, legend: false } });
    expect(Buffer.from(withLegend.getImageData(0, 0, 400, 200).data).equals(Buffer.from(without.getImageData(0, 0, 400, 200).data))).toBe(true);
  });

  test('show.heatmap false leaves the floor bare', () => {
    const probe = draw({ result: { visits }, show: { ...NO_ROBOT, heatmap: false } });
    expect(near(probe(35, 15), WHITE)).toBe(true);
  });

  test('a visits grid of the wrong size is refused clearly', () => {
    const { ctx } = makeCanvas(400, 200);
    const bad = { width: 10, height: 5, counts: [1, 2, 3] };
    expect(() => drawScene(ctx, { arena: testArena(), result: { visits: bad }, scale: SCALE })).toThrow('width*height counts, got 10×5 and 3 counts');
  });
});

describe('drawScene: trail', () => {
  const path = [[10, 25, 0], [20, 25, 0], [30, 25, 0], [40, 25, 0]];

  test('the trail is drawn in its colour, the floor beside it stays clear', () => {
    const probe = draw({ result: { path }, show: NO_ROBOT });
    expect(near(probe(25, 25), TRAIL, 6)).toBe(true);
    expect(near(probe(25, 28), WHITE)).toBe(true);
  });

  test('the trail stays visible over the hottest heatmap cells', () => {
    const visits = visitsWith(10, 5, { '2,2': 80 });
    const probe = draw({ result: { path, visits }, show: NO_ROBOT });
    expect(near(probe(25, 25), TRAIL, 6)).toBe(true);
    expect(near(probe(25, 28), TRAIL, 40)).toBe(false);
  });

  test('while replaying, the trail stops at the frame', () => {
    const frame = { x: 20, y: 25, heading: 0, step: 1 };
    const probe = draw({ result: { path }, frame, show: NO_ROBOT });
    expect(near(probe(15, 25), TRAIL, 6)).toBe(true);
    expect(near(probe(35, 25), WHITE)).toBe(true);
  });

  test('pixelRatio keeps the on-screen width on a high-density canvas', () => {
    const trailRows = (pixelRatio) => {
      const { ctx } = makeCanvas(400, 200);
      drawScene(ctx, { arena: testArena(), result: { path }, scale: SCALE, pixelRatio, show: NO_ROBOT });
      let rows = 0;
      for (let y = 80; y < 120; y += 1) if (near(pixelAt(ctx, 100, y), TRAIL, 40)) rows += 1;
      return rows;
    };
    expect(trailRows(1)).toBeGreaterThanOrEqual(2);
    expect(trailRows(2)).toBeGreaterThan(trailRows(1));
  });

  test('in a wrapping world, leaving one edge does not draw a line across the arena', () => {
    const { ctx } = makeCanvas(400, 200);
    const wrapPath = [[90, 25, 0], [97, 25, 0], [3, 25, 0], [10, 25, 0]];
    drawScene(ctx, { arena: testArena({ wrap: true }), result: { path: wrapPath }, scale: SCALE, show: NO_ROBOT });
    expect(near(pixelAt(ctx, 50 * SCALE, 25 * SCALE), WHITE)).toBe(true);
    expect(near(pixelAt(ctx, 93 * SCALE, 25 * SCALE), TRAIL, 6)).toBe(true);
    expect(near(pixelAt(ctx, 7 * SCALE, 25 * SCALE), TRAIL, 6)).toBe(true);
  });
});

describe('drawScene: robot and sensors', () => {
  const arena = testArena({ start: [{ x: 40, y: 25, heading: 90 }] });
  const ORANGE = [0xf2, 0x8c, 0x28];

  test('with no result the robot stands on the first start pose, its heading mark in front', () => {
    const { ctx } = makeCanvas(400, 200);
    drawScene(ctx, { arena, scale: SCALE });
    const at = (x, y) => pixelAt(ctx, x, y);
    expect(near(at(160, 100), WHITE, 20)).toBe(false); // body
    expect(near(at(160, 100 - 33), ORANGE)).toBe(true); // heading 90: the mark points up
    expect(near(at(160, 100 + 33), WHITE)).toBe(true); // nothing behind
  });

  test('the robot follows the profile\u2019s body radius', () => {
    const { ctx } = makeCanvas(400, 200);
    const profile = { ...DEFAULT_PROFILE, bodyRadiusCm: 4 };
    drawScene(ctx, { arena, profile, scale: SCALE });
    expect(near(pixelAt(ctx, 160, 100 - 18), ORANGE)).toBe(true);
  });

  const sensing = { x: 20, y: 15, heading: 0, distanceCm: 22, colour: { r: 0, g: 200, b: 0, name: 'green' }, bump: false, step: 0 };

  test('the ultrasonic ray reaches its hit point, and no further', () => {
    const probe = draw({ frame: sensing });
    expect(near(probe(42, 15), [0x15, 0x65, 0xc0])).toBe(true);
    expect(near(probe(52, 15), TABLE.green)).toBe(true); // the wall it hit
  });

  test('the ray turns orange when an obstacle is closer than the threshold', () => {
    const probe = draw({ frame: { ...sensing, distanceCm: 6 } });
    expect(near(probe(31.5, 15), [0xe6, 0x51, 0x00])).toBe(true);
  });

  test('with nothing in range the ray is dashed to its maximum range', () => {
    const probe = draw({ frame: { ...sensing, heading: 180, x: 90, y: 10, distanceCm: 255 } });
    const samples = [];
    for (let x = 30; x < 70; x += 0.5) samples.push(near(probe(x, 10), [0x15, 0x65, 0xc0], 8));
    expect(samples.some(Boolean)).toBe(true);
    expect(samples.every(Boolean)).toBe(false);
  });

  test('the colour spot is filled with the sensed colour', () => {
    const probe = draw({ frame: sensing });
    expect(near(probe(28, 15), [0, 200, 0])).toBe(true);
  });

  test('a bump flashes at the front', () => {
    const arcPoint = [80 + 41.6 * Math.cos(0.5), 60 + 41.6 * Math.sin(0.5)];
    const bumped = draw({ frame: { ...sensing, bump: true } });
    const clear = draw({ frame: sensing });
    expect(near(bumped(arcPoint[0] / SCALE, arcPoint[1] / SCALE), [0xd5, 0, 0], 30)).toBe(true);
    expect(near(clear(arcPoint[0] / SCALE, arcPoint[1] / SCALE), WHITE)).toBe(true);
  });
});
