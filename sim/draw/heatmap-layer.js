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
  // One path per distinct count (cells sharing a count share a colour): a few dozen fills
  // instead of one per cell, which keeps a 100×100 world quick to redraw every frame.
  const cellsByCount = new Map();
  visits.counts.forEach((count, i) => {
    if (!(count > 0)) return;
    if (!cellsByCount.has(count)) cellsByCount.set(count, []);
    cellsByCount.get(count).push(i);
  });
  ctx.save();
  ctx.globalAlpha = alpha;
  for (const [count, cells] of cellsByCount) {
    ctx.beginPath();
    for (const i of cells) {
      const col = i % visits.width;
      const row = (i - col) / visits.width;
      const cell = snappedRect(transform, col * cellW, row * cellH, cellW, cellH);
      ctx.rect(cell.x, cell.y, cell.width, cell.height);
    }
    const [r, g, b] = heatmapColour(countToUnit(count, max, scale));
    ctx.fillStyle = `rgb(${r}, ${g}, ${b})`;
    ctx.fill();
  }
  ctx.restore();
  return max;
}

module.exports = { HEATMAP_ALPHA, drawHeatmap };
