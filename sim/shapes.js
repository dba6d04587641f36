'use strict';
// Point tests and outlines for the arena format's two shapes (rect, polygon), in cm.

/** Even-odd point-in-polygon test (works for concave polygons). */
function insidePolygon(points, x, y) {
  let inside = false;
  for (let i = 0, j = points.length - 1; i < points.length; j = i, i += 1) {
    const xi = points[i][0];
    const yi = points[i][1];
    const xj = points[j][0];
    const yj = points[j][1];
    if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** Whether (x, y) lies in the shape; rectangles include their top/left edges, exclude bottom/right. */
function insideShape(shape, x, y) {
  if (shape.shape === 'rect') return x >= shape.x && x < shape.x + shape.w && y >= shape.y && y < shape.y + shape.h;
  return insidePolygon(shape.points, x, y);
}

/** The shape's corner points in order, as [[x, y], …]. */
function outline(shape) {
  if (shape.shape === 'polygon') return shape.points;
  const { x, y, w, h } = shape;
  return [[x, y], [x + w, y], [x + w, y + h], [x, y + h]];
}

module.exports = { insideShape, insidePolygon, outline };
