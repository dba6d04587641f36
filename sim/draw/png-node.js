'use strict';
// PNG export in Node (`evobot run --png`, the evolver's gallery): the scene on an @napi-rs/canvas
// with a title, an optional caption and the legend strip under the arena.
const { createCanvas } = require('@napi-rs/canvas');
const { drawScene, DEFAULT_SHOW } = require('./scene');
const { drawLegend, resultCounters } = require('./legend');
const { fontOf } = require('./shapes');
const { arenaExtent } = require('./transform');

const MARGIN = 16;
const BACKGROUND = '#f6f5f0';

function checkWidth(width) {
  if (!Number.isInteger(width) || width < 200 || width > 8000) {
    throw new Error(`PNG width: expected a whole number of pixels from 200 to 8000, got ${width}`);
  }
}

function drawTitle(ctx, arena, caption, width) {
  ctx.fillStyle = '#1b1b1b';
  ctx.textBaseline = 'alphabetic';
  ctx.font = fontOf(22, 'bold');
  ctx.fillText(arena.title || arena.name || 'Arena', MARGIN, MARGIN + 20);
  if (!caption) return;
  ctx.fillStyle = '#444444';
  ctx.font = fontOf(15);
  let text = String(caption);
  // Long captions (evolved phenotypes) are shortened with an ellipsis rather than run off the edge.
  while (text.length > 1 && ctx.measureText(text).width > width - 2 * MARGIN) text = `${text.slice(0, -2)}…`;
  ctx.fillText(text, MARGIN, MARGIN + 44);
}

/**
 * The picture as PNG bytes. `width` is the image width in px; the height follows the arena's
 * proportions. `caption` is a line under the title (the program, a run's seed, …).
 */
function renderPng({ arena, result, frame, profile, width = 800, show = {}, caption, heatmapScale = 'log' }) {
  checkWidth(width);
  const layers = { ...DEFAULT_SHOW, legend: true, ...show };
  const extent = arenaExtent(arena);
  const titleHeight = MARGIN + (caption ? 54 : 30);
  const scale = (width - 2 * MARGIN) / extent.width;
  const arenaHeight = Math.round(extent.height * scale);
  const withLegend = layers.legend && Boolean(result);
  const legendHeight = withLegend ? 76 : 0;
  const height = titleHeight + arenaHeight + legendHeight + MARGIN;
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = BACKGROUND;
  ctx.fillRect(0, 0, width, height);
  drawTitle(ctx, arena, caption, width);
  ctx.fillStyle = 'rgba(0, 0, 0, 0.12)';
  ctx.fillRect(MARGIN - 2, titleHeight - 2, width - 2 * MARGIN + 4, arenaHeight + 4);
  const { maxCount } = drawScene(ctx, {
    arena, result, frame, profile, heatmapScale,
    show: { ...layers, legend: false },
    scale,
    offset: { x: MARGIN, y: titleHeight },
  });
  if (withLegend) {
    const box = { x: MARGIN, y: titleHeight + arenaHeight + 14, width: width - 2 * MARGIN, height: legendHeight - 14 };
    const heatmap = layers.heatmap && result.visits;
    drawLegend(ctx, box, { maxCount: heatmap ? maxCount : 0, scale: heatmapScale, counters: resultCounters(result, arena) });
  }
  return canvas.toBuffer('image/png');
}

module.exports = { renderPng };
