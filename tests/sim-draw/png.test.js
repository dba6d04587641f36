'use strict';
const { loadImage } = require('@napi-rs/canvas');
const { renderPng, layoutFor } = require('../../sim/draw/png-node');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { makeCanvas, pixelAt, near, testArena, visitsWith } = require('./canvas-probe');

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const result = {
  goalReached: false, steps: 3, moves: 3, turns: 0, obstaclesDetected: 0, bumps: 0, foodEaten: 0,
  fitness: { maze: 10, codelength: 1.5, omega: 1 },
  visits: visitsWith(10, 5, { '1,2': 1, '2,2': 1, '3,2': 1, '4,2': 9 }),
  path: [[10, 25, 0], [20, 25, 0], [30, 25, 0], [40, 25, 0]],
};

/** Width and height from the PNG's IHDR chunk. */
function pngSize(buffer) {
  return { width: buffer.readUInt32BE(16), height: buffer.readUInt32BE(20) };
}

async function decode(buffer) {
  const image = await loadImage(buffer);
  const { ctx } = makeCanvas(image.width, image.height);
  ctx.drawImage(image, 0, 0);
  return ctx;
}

describe('renderPng', () => {
  test('is a PNG of the asked width, as tall as the arena\u2019s proportions need', () => {
    const png = renderPng({ arena: testArena(), result, caption: 'forward' });
    expect(png.subarray(0, 8).equals(SIGNATURE)).toBe(true);
    const { width, height } = pngSize(png);
    expect(width).toBe(800);
    // 768 px of arena width for 100 cm → 384 px of arena height, plus the title and legend.
    expect(height).toBeGreaterThan(384 + 60);
    expect(height).toBeLessThan(384 + 220);
  });

  test('the arena appears in it with its colours and the trail', async () => {
    const png = renderPng({ arena: testArena(), result, width: 400 });
    const ctx = await decode(png);
    const layout = layoutFor(testArena(), 400, { withLegend: true });
    expect(layout.scale).toBeCloseTo((400 - 2 * layout.margin) / 100, 10);
    const at = (x, y) => pixelAt(ctx, layout.margin + x * layout.scale, layout.arenaTop + y * layout.scale);
    expect(near(at(82, 32), DEFAULT_PROFILE.colourTable.yellow)).toBe(true);
    expect(near(at(25, 25), [0xe8, 0x17, 0x5d], 6)).toBe(true);
  });

  test('without a result there is no legend strip, so the image is shorter', () => {
    const withResult = pngSize(renderPng({ arena: testArena(), result })).height;
    const bare = pngSize(renderPng({ arena: testArena() })).height;
    expect(bare).toBeLessThan(withResult);
  });

  test('a caption adds a line under the title', () => {
    const plain = pngSize(renderPng({ arena: testArena() })).height;
    const captioned = pngSize(renderPng({ arena: testArena(), caption: 'seed 4' })).height;
    expect(captioned).toBeGreaterThan(plain);
  });

  test('text and margins grow with the image width', () => {
    const small = layoutFor(testArena(), 400, { caption: 'x', withLegend: true });
    const large = layoutFor(testArena(), 1600, { caption: 'x', withLegend: true });
    expect(large.title.sizePx).toBeGreaterThan(small.title.sizePx);
    expect(large.legend.height).toBeGreaterThan(small.legend.height);
    expect(pngSize(renderPng({ arena: testArena(), result, width: 1600, caption: 'x' })).height).toBe(large.height);
  });

  test('a bad width is refused with what was expected', () => {
    expect(() => renderPng({ arena: testArena(), width: 12 })).toThrow('PNG width: expected a whole number of pixels from 200 to 8000, got 12');
    expect(() => renderPng({ arena: testArena(), width: 'wide' })).toThrow('got wide');
  });
});
