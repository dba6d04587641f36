'use strict';
// The heatmap's colour scale: viridis (van der Walt and Smith, matplotlib 2.0). Its lightness
// rises steadily from dark violet to bright yellow, so "more visits" always reads as "brighter",
// also for people with red-green colour blindness and on a greyscale print.
// Eleven control points at t = 0, 0.1, ... 1 of the published map; linear interpolation between
// neighbours stays within a few units of the full 256-entry table.
const VIRIDIS = Object.freeze([
  [68, 1, 84], [72, 36, 117], [65, 68, 135], [53, 95, 141], [42, 120, 142], [33, 145, 140],
  [34, 168, 132], [68, 191, 112], [122, 209, 81], [189, 223, 38], [253, 231, 37],
]);

/** The scale's colour at t ∈ [0, 1] (clamped) as [r, g, b] integers. */
function heatmapColour(t) {
  const clamped = Number.isFinite(t) ? Math.min(1, Math.max(0, t)) : 0;
  const position = clamped * (VIRIDIS.length - 1);
  const index = Math.min(VIRIDIS.length - 2, Math.floor(position));
  const fraction = position - index;
  const low = VIRIDIS[index];
  const high = VIRIDIS[index + 1];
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

/** The count that sits at `unit` on the scale: the inverse of countToUnit, for legend ticks. */
function unitToCount(unit, maxCount, scale = 'log') {
  return scale === 'log' ? Math.expm1(unit * Math.log1p(maxCount)) : unit * maxCount;
}

module.exports = { VIRIDIS, SCALES, heatmapColour, countToUnit, unitToCount };
