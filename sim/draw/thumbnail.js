'use strict';
// Arena thumbnails for the arena picker and the gallery cards: the arena and the robot's start,
// fitted into a square, without legend or text (they are too small to read).
const { drawScene } = require('./scene');
const { fitTransform } = require('./transform');

const THUMBNAIL_LAYERS = Object.freeze({ trail: false, heatmap: false, legend: false, robot: true, sensors: false, grid: false });

/**
 * Draws `arena` into the size×size square at (x, y) of ctx, centred; with `result` its trail too
 * (gallery cards show where an evolved behaviour went). `size`, x and y are canvas px; give
 * `pixelRatio` on a high-density canvas. Returns the transform used.
 */
function renderThumbnail(ctx, arena, { size = 96, x = 0, y = 0, result, profile, pixelRatio = 1 } = {}) {
  const fit = fitTransform(arena, size, size, { x, y, margin: 1 });
  const layers = { ...THUMBNAIL_LAYERS, trail: Boolean(result?.path), robot: !result?.path };
  const { transform } = drawScene(ctx, {
    arena, result, profile, pixelRatio, show: layers, scale: fit.scale, offset: { x: fit.offsetX, y: fit.offsetY },
  });
  return transform;
}

module.exports = { renderThumbnail };
