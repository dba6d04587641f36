'use strict';
// PNG export in Node (`evobot run --png`, the evolver's gallery): the scene on an @napi-rs/canvas
// with a title, an optional caption and the legend strip under the arena.
const { createCanvas } = require('@napi-rs/canvas');
const { drawScene, DEFAULT_SHOW } = require('./scene');
const { drawLegend, resultCounters } = require('./legend');
const { fontOf } = require('./shapes');
const { arenaExtent } = require('./transform');

const BACKGROUND = '#f6f5f0';
const DESIGN_WIDTH = 800; // the width the sizes below are chosen for; others scale them

function checkWidth(width) {
  if (!Number.isInteger(width) || width < 200 || width > 8000) {
    throw new Error(`PNG width: expected a whole number of pixels from 200 to 8000, got ${width}`);
  }
}

/** Where everything goes, in px, for an image `width` wide: text and margins grow with it. */
function layoutFor(arena, width, { caption, withLegend }) {
  const ui = Math.min(3, Math.max(0.6, width / DESIGN_WIDTH));
  const margin = Math.round(16 * ui);
  const extent = arenaExtent(arena);
  const scale = (width - 2 * margin) / extent.width;
  const title = { x: margin, baseline: margin + 20 * ui, sizePx: 22 * ui };
  const captionLine = { x: margin, baseline: margin + 44 * ui, sizePx: 15 * ui };
  const arenaTop = margin + Math.round((caption ? 54 : 30) * ui);
  const arenaHeight = Math.round(extent.height * scale);
  const legendGap = Math.round(14 * ui);
  const legendHeight = withLegend ? Math.round(62 * ui) : 0;
  const legend = { x: margin, y: arenaTop + arenaHeight + legendGap, width: width - 2 * margin, height: legendHeight };
  const height = legend.y + legendHeight + (withLegend ? 0 : -legendGap) + margin;
  return { ui, margin, scale, title, captionLine, arenaTop, arenaHeight, legend, height };
}

function drawTitle(ctx, arena, caption, layout, width) {
  ctx.fillStyle = '#1b1b1b';
  ctx.textBaseline = 'alphabetic';
  ctx.font = fontOf(layout.title.sizePx, 'bold');
  ctx.fillText(arena.title || arena.name || 'Arena', layout.title.x, layout.title.baseline);
  if (!caption) return;
  ctx.fillStyle = '#444444';
  ctx.font = fontOf(layout.captionLine.sizePx);
  let text = String(caption);
  // Long captions (evolved phenotypes) are shortened with an ellipsis rather than run off the edge.
  while (text.length > 1 && ctx.measureText(text).width > width - 2 * layout.margin) text = `${text.slice(0, -2)}…`;
  ctx.fillText(text, layout.captionLine.x, layout.captionLine.baseline);
}

/**
 * The picture as PNG bytes. `width` is the image width in px; the height follows the arena's
 * proportions. `caption` is a line under the title (the program, a run's seed, …).
 */
function renderPng({ arena, result, frame, profile, width = DESIGN_WIDTH, show = {}, caption, heatmapScale = 'log' }) {
  checkWidth(width);
  const layers = { ...DEFAULT_SHOW, legend: true, ...show };
  const withLegend = layers.legend && Boolean(result);
  const layout = layoutFor(arena, width, { caption, withLegend });
  const canvas = createCanvas(width, layout.height);
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = BACKGROUND;
  ctx.fillRect(0, 0, width, layout.height);
  drawTitle(ctx, arena, caption, layout, width);
  const edge = Math.max(1, Math.round(2 * layout.ui));
  ctx.fillStyle = 'rgba(0, 0, 0, 0.12)';
  ctx.fillRect(layout.margin - edge, layout.arenaTop - edge, width - 2 * layout.margin + 2 * edge, layout.arenaHeight + 2 * edge);
  const { maxCount } = drawScene(ctx, {
    arena, result, frame, profile, heatmapScale,
    show: { ...layers, legend: false },
    scale: layout.scale,
    offset: { x: layout.margin, y: layout.arenaTop },
    pixelRatio: layout.ui,
  });
  if (withLegend) {
    const heatmap = layers.heatmap && result.visits;
    drawLegend(ctx, layout.legend, { maxCount: heatmap ? maxCount : 0, scale: heatmapScale, counters: resultCounters(result, arena) });
  }
  return canvas.toBuffer('image/png');
}

module.exports = { renderPng, layoutFor };
