'use strict';
// The visit-count heatmap: one cell of `visits` per arena cell, painted semi-transparently over
// the floor so the arena stays recognisable; cells never visited stay clear.
const { heatmapColour, countToUnit } = require('./colour-map');
const { arenaExtent, snappedRect } = require('./transform');

const HEATMAP_ALPHA = 0.8;

/** The largest count in a visits grid (0 when empty). */
function maxVisits(visits) {
  let max = 0;
  for (const count of visits.counts) if (count > max) max = count;
  return max;
}

function checkVisits(visits) {
  const { width, height, counts } = visits;
  if (!(width > 0) || !(height > 0) || !counts || counts.length !== width * height) {
    throw new Error(`visits: expected {width, height, counts} with width*height counts, got ${width}×${height} and ${counts ? counts.length : 'no'} counts`);
  }
}

/**
 * Paints the heatmap; returns the largest count so a legend can label its top.
 * The visits grid spans the whole arena, so a cell is extent / grid size world units wide.
 */
function drawHeatmap(ctx, arena, visits, transform, { scale = 'log', alpha = HEATMAP_ALPHA } = {}) {
  checkVisits(visits);
  const extent = arenaExtent(arena);
  const cellW = extent.width / visits.width;
  const cellH = extent.height / visits.height;
  const max = maxVisits(visits);
  ctx.save();
  ctx.globalAlpha = alpha;
  for (let row = 0; row < visits.height; row += 1) {
    for (let col = 0; col < visits.width; col += 1) {
      const count = visits.counts[row * visits.width + col];
      if (!(count > 0)) continue;
      const cell = snappedRect(transform, col * cellW, row * cellH, cellW, cellH);
      const [r, g, b] = heatmapColour(countToUnit(count, max, scale));
      ctx.fillStyle = `rgb(${r}, ${g}, ${b})`;
      ctx.fillRect(cell.x, cell.y, cell.width, cell.height);
    }
  }
  ctx.restore();
  return max;
}

module.exports = { HEATMAP_ALPHA, drawHeatmap, maxVisits };
