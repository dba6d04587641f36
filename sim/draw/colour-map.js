'use strict';
// The heatmap's colour scale: cividis (Nuñez, Anderton and Renslow, PLoS ONE 2018), the map
// matplotlib ships for colour-vision deficiency. It runs from dark blue through grey to yellow
// with steadily rising lightness, so "more visits" always reads as "brighter", with the common
// deficiencies and on a greyscale print too. Unlike viridis it has no green, which would blend
// with the thesis's green maze walls and hedges.
// Eleven control points at t = 0, 0.1, ... 1, sampled from the published 256-entry table;
// linear interpolation between neighbours stays within a unit or two of the full table.
const CIVIDIS = Object.freeze([
  [0, 34, 78], [10, 52, 112], [53, 69, 108], [79, 87, 108], [102, 105, 112], [124, 123, 120],
  [148, 142, 119], [174, 162, 113], [200, 184, 102], [228, 206, 82], [254, 232, 56],
]);

/** The scale's colour at t ∈ [0, 1] (clamped) as [r, g, b] integers. */
function heatmapColour(t) {
  const clamped = Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
  const position = clamped * (CIVIDIS.length - 1);
  const index = Math.min(CIVIDIS.length - 2, Math.floor(position));
  const fraction = position - index;
  const low = CIVIDIS[index];
  const high = CIVIDIS[index + 1];
  return low.map((channel, i) => Math.round(channel + (high[i] - channel) * fraction));
}

const SCALES = Object.freeze(['log', 'linear']);

/**
 * Where a visit count sits on the scale. The default is logarithmic because visit counts are
 * very skewed: a robot that spins in a corner piles hundreds of visits on one cell while the
 * cells it crossed once hold 1, and a linear scale would paint the whole route the bottom colour.
 * log(1 + count) keeps a single visit visible and the busiest cell at the top.
 */
function countToUnit(count, maxCount, scale = 'log') {
  if (!SCALES.includes(scale)) {
    throw new Error(`heatmap scale: expected one of ${SCALES.join(', ')}, got ${JSON.stringify(scale)}`);
  }
  if (!(count > 0) || !(maxCount > 0)) return 0;
  const unit = scale === 'log' ? Math.log1p(count) / Math.log1p(maxCount) : count / maxCount;
  return Math.min(1, unit);
}

module.exports = { CIVIDIS, heatmapColour, countToUnit };
