'use strict';
// World ↔ canvas transform. World units are the arena's own: cm in a continuous arena, cells in
// a grid arena (both have y growing downwards, as on screen), so the map is a scale and a shift.
// The app uses canvasToWorld for clicks and drags in the arena view.

/** The arena's extent in world units. */
function arenaExtent(arena) {
  return { width: arena.width, height: arena.height };
}

/**
 * A transform drawing world point (0, 0) at canvas (offsetX, offsetY), `scale` px per unit.
 * `pixelRatio` (the screen's devicePixelRatio) scales the fixed-size parts (line widths, labels),
 * so they keep their on-screen size on a high-density canvas.
 */
function createTransform({ scale, offsetX = 0, offsetY = 0, pixelRatio = 1 }) {
  if (!(scale > 0) || !Number.isFinite(scale)) {
    throw new Error(`drawing scale: expected a positive number of pixels per unit, got ${scale}`);
  }
  return Object.freeze({
    scale,
    offsetX,
    offsetY,
    pixelRatio,
    px: (size) => size * pixelRatio,
    worldToCanvas: (x, y) => ({ x: offsetX + x * scale, y: offsetY + y * scale }),
    canvasToWorld: (x, y) => ({ x: (x - offsetX) / scale, y: (y - offsetY) / scale }),
    toCanvasLength: (length) => length * scale,
  });
}

/** The largest transform that shows the whole arena inside a box, centred, `margin` px around. */
function fitTransform(arena, boxWidth, boxHeight, { margin = 0, x = 0, y = 0, pixelRatio = 1 } = {}) {
  const extent = arenaExtent(arena);
  const scale = Math.min((boxWidth - 2 * margin) / extent.width, (boxHeight - 2 * margin) / extent.height);
  if (!(scale > 0)) {
    throw new Error(`drawing box ${boxWidth}×${boxHeight} px is too small for a ${margin} px margin`);
  }
  return createTransform({
    scale,
    offsetX: x + (boxWidth - extent.width * scale) / 2,
    offsetY: y + (boxHeight - extent.height * scale) / 2,
    pixelRatio,
  });
}

/**
 * The canvas rectangle of a world-aligned box, edges rounded to whole pixels, so boxes that share
 * an edge in the world (heatmap cells, grid walls) meet on screen without seams or overlaps.
 */
function snappedRect(transform, x, y, width, height) {
  const topLeft = transform.worldToCanvas(x, y);
  const bottomRight = transform.worldToCanvas(x + width, y + height);
  const [x0, y0, x1, y1] = [topLeft.x, topLeft.y, bottomRight.x, bottomRight.y].map(Math.round);
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
}

/** Unit vector of a heading (degrees, 0 = east, 90 = north = up the screen, so y flips). */
function headingVector(headingDeg) {
  const radians = (headingDeg * Math.PI) / 180;
  return { dx: Math.cos(radians), dy: -Math.sin(radians) };
}

module.exports = { arenaExtent, createTransform, fitTransform, snappedRect, headingVector };
