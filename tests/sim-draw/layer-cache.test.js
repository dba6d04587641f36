'use strict';
// The arena view keeps the floor and the walls in cached layers between replay frames
// (sim/draw/layer-cache.js): every frame must still look like a full redraw of that frame.
const { createCanvas } = require('@napi-rs/canvas');
const { drawScene } = require('../../sim/draw');
const { createLayerCache } = require('../../sim/draw/layer-cache');
const { runEpisode } = require('../../sim/episode');
const { getArena } = require('../../sim/arenas');
const { parse } = require('../../lang');

const WIDTH = 360;
const HEIGHT = 270;

/** The largest difference of any channel of any pixel between two pictures. */
function largestDifference(a, b) {
  const pa = a.getImageData(0, 0, WIDTH, HEIGHT).data;
  const pb = b.getImageData(0, 0, WIDTH, HEIGHT).data;
  let worst = 0;
  for (let i = 0; i < pa.length; i += 1) worst = Math.max(worst, Math.abs(pa[i] - pb[i]));
  return worst;
}

function replayBothWays(arenaName, program, frames) {
  const arena = getArena(arenaName);
  const episode = runEpisode({ program: parse(program), arena, steps: 120, trace: true });
  const { frames: all, ...result } = episode;
  const cached = createCanvas(WIDTH, HEIGHT).getContext('2d');
  const cache = createLayerCache((width, height) => createCanvas(width, height));
  let layerPaints = 0;
  const counting = { draw: (ctx, name, key, paint) => cache.draw(ctx, name, key, (layer) => { layerPaints += 1; paint(layer); }) };
  const worst = [];
  for (const index of frames) {
    const scene = { arena, result, frame: all[index], show: { trail: true, heatmap: true, sensors: true } };
    cached.clearRect(0, 0, WIDTH, HEIGHT);
    drawScene(cached, { ...scene, cache: counting });
    const full = createCanvas(WIDTH, HEIGHT).getContext('2d');
    drawScene(full, scene);
    worst.push(largestDifference(cached, full));
  }
  return { worst, layerPaints };
}

describe('cached floor and structure layers', () => {
  test('a continuous arena: every frame of a replay matches its full redraw, and the layers are painted once', () => {
    const { worst, layerPaints } = replayBothWays('colour', 'ifelse (obstacle-ahead?) [left 30] [forward] forward right', [0, 1, 2, 30, 60, 119, 5]);
    for (const w of worst) expect(w).toBeLessThanOrEqual(2); // antialiased edges composited from a layer may round differently
    expect(layerPaints).toBe(2); // floor, structure
  });

  test('a grid world with food: the structure is painted again when food is eaten, and frames still match', () => {
    const { worst, layerPaints } = replayBothWays('santa-fe', 'ifelse food-ahead? [move] [ifelse food-ahead? [move] [right]] move', [0, 10, 40, 80, 119]);
    for (const w of worst) expect(w).toBeLessThanOrEqual(2);
    expect(layerPaints).toBeGreaterThan(2);
  });

  test('a different size or arena paints the layers again', () => {
    const cache = createLayerCache((width, height) => createCanvas(width, height));
    let paints = 0;
    const paint = () => { paints += 1; };
    const small = createCanvas(100, 80).getContext('2d');
    cache.draw(small, 'floor', ['a', 1], paint);
    cache.draw(small, 'floor', ['a', 1], paint);
    expect(paints).toBe(1);
    cache.draw(small, 'floor', ['b', 1], paint);
    cache.draw(createCanvas(120, 80).getContext('2d'), 'floor', ['b', 1], paint);
    expect(paints).toBe(3);
  });
});
