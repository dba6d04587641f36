'use strict';
// Test helpers: a real @napi-rs/canvas, pixel probes, and small hand-made arenas.
const { createCanvas } = require('@napi-rs/canvas');

function makeCanvas(width, height) {
  const canvas = createCanvas(width, height);
  return { canvas, ctx: canvas.getContext('2d') };
}

/** [r, g, b, a] of the pixel at canvas (x, y). */
function pixelAt(ctx, x, y) {
  return Array.from(ctx.getImageData(Math.floor(x), Math.floor(y), 1, 1).data);
}

/** True when two colours differ by at most `tolerance` per channel (r, g, b only). */
function near(actual, expected, tolerance = 3) {
  return [0, 1, 2].every((i) => Math.abs(actual[i] - expected[i]) <= tolerance);
}

/** The colour seen when `top` is painted with `alpha` over `under`. */
function blend(top, under, alpha) {
  return top.map((c, i) => Math.round(alpha * c + (1 - alpha) * under[i]));
}

/** A 100×50 cm continuous arena with one of everything, far enough apart to probe separately. */
function testArena(overrides = {}) {
  return {
    format: 'evobot-arena',
    version: 1,
    name: 'probe',
    title: 'Probe arena',
    kind: 'continuous',
    width: 100,
    height: 50,
    cellSize: 10,
    floor: 'white',
    boundary: { colour: 'red' },
    regions: [
      { shape: 'rect', x: 0, y: 30, w: 30, h: 20, colour: 'blue' },
      { shape: 'rect', x: 20, y: 40, w: 20, h: 10, colour: 'pink' },
    ],
    walls: [{ shape: 'rect', x: 50, y: 0, w: 4, h: 20, colour: 'green' }],
    obstacles: [{ shape: 'polygon', points: [[60, 30], [70, 30], [65, 40]] }],
    goal: { shape: 'rect', x: 80, y: 30, w: 18, h: 18, colour: 'yellow' },
    start: [{ x: 10, y: 10, heading: 0 }],
    ...overrides,
  };
}

/** A visits grid for an arena whose cells are all 0 except the given {"col,row": count}. */
function visitsWith(width, height, cells) {
  const counts = new Array(width * height).fill(0);
  for (const [key, count] of Object.entries(cells)) {
    const [col, row] = key.split(',').map(Number);
    counts[row * width + col] = count;
  }
  return { width, height, counts };
}

module.exports = { makeCanvas, pixelAt, near, blend, testArena, visitsWith };
