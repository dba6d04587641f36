'use strict';
// The arena's colours, rasterised once at 1 cm: what the downward colour sensor sees at any point.
// Layers are painted in the order the drawing uses: floor, regions (in order), goal, walls,
// obstacles; outside the arena lies the boundary wall's colour (or bare floor on an open edge).
// Each raster cell holds an index into a small palette of the arena's distinct colours.
const { insideShape, outline } = require('./shapes');

const RASTER_CM = 1;

function shapeBounds(shape) {
  const points = outline(shape);
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  return { minX: Math.min(...xs), maxX: Math.max(...xs), minY: Math.min(...ys), maxY: Math.max(...ys) };
}

/** @returns {{palette: string[], colourAt(x, y): number}} colourAt gives a palette index */
function createFloorMap(arena) {
  const palette = [];
  const indexOf = (colour) => {
    let i = palette.indexOf(colour);
    if (i < 0) { i = palette.length; palette.push(colour); }
    return i;
  };
  const cols = Math.ceil(arena.width / RASTER_CM);
  const rows = Math.ceil(arena.height / RASTER_CM);
  const cells = new Uint8Array(cols * rows).fill(indexOf(arena.floor));
  const outside = indexOf(arena.boundary ? arena.boundary.colour : arena.floor);
  const layers = [...arena.regions, ...(arena.goal ? [arena.goal] : []), ...arena.walls, ...arena.obstacles];
  if (palette.length + layers.length > 255) throw new Error(`arena ${arena.name} has more than 255 colours`);

  for (const shape of layers) {
    const colour = indexOf(shape.colour);
    const b = shapeBounds(shape);
    const c0 = Math.max(0, Math.floor(b.minX / RASTER_CM));
    const c1 = Math.min(cols - 1, Math.ceil(b.maxX / RASTER_CM));
    const r0 = Math.max(0, Math.floor(b.minY / RASTER_CM));
    const r1 = Math.min(rows - 1, Math.ceil(b.maxY / RASTER_CM));
    for (let r = r0; r <= r1; r += 1) {
      for (let c = c0; c <= c1; c += 1) {
        // A raster cell takes the colour of the shape covering its centre.
        if (insideShape(shape, (c + 0.5) * RASTER_CM, (r + 0.5) * RASTER_CM)) cells[r * cols + c] = colour;
      }
    }
  }

  function colourAt(x, y) {
    const c = Math.floor(x / RASTER_CM);
    const r = Math.floor(y / RASTER_CM);
    if (c < 0 || r < 0 || c >= cols || r >= rows) return outside;
    return cells[r * cols + c];
  }

  return { palette, colourAt };
}

module.exports = { createFloorMap };
