'use strict';
// The arena's colours, rasterised once at 1 cm: what the downward colour sensor sees at any point.
// Layers are painted in the order the drawing uses: floor, regions (in order), goal, walls,
// obstacles; outside the arena lies the boundary wall's colour (or bare floor on an open edge).
// Each raster cell holds an index into a small palette of the arena's distinct colours.

const RASTER_CM = 1; // a power of two (1): multiplying by PER_RASTER_CM is dividing by it, exactly
const PER_RASTER_CM = 1 / RASTER_CM;

// A raster cell takes the colour of the shape covering its centre (insideShape's rule).
function paintRect(cells, cols, rows, { x, y, w, h }, colour) {
  const c0 = Math.max(0, Math.ceil(x / RASTER_CM - 0.5));
  const c1 = Math.min(cols - 1, Math.ceil((x + w) / RASTER_CM - 0.5) - 1);
  const r0 = Math.max(0, Math.ceil(y / RASTER_CM - 0.5));
  const r1 = Math.min(rows - 1, Math.ceil((y + h) / RASTER_CM - 0.5) - 1);
  for (let r = r0; r <= r1; r += 1) cells.fill(colour, r * cols + c0, r * cols + c1 + 1);
}

/** Even-odd scanline fill through the cell centres of each row (concave polygons too). */
function paintPolygon(cells, cols, rows, points, colour) {
  const crossings = [];
  for (let r = 0; r < rows; r += 1) {
    const y = (r + 0.5) * RASTER_CM;
    crossings.length = 0;
    for (let i = 0, j = points.length - 1; i < points.length; j = i, i += 1) {
      const yi = points[i][1];
      const yj = points[j][1];
      if ((yi > y) !== (yj > y)) crossings.push(points[i][0] + ((points[j][0] - points[i][0]) * (y - yi)) / (yj - yi));
    }
    crossings.sort((a, b) => a - b);
    for (let k = 0; k + 1 < crossings.length; k += 2) {
      // centres x with left <= x < right, as insidePolygon decides them
      const c0 = Math.max(0, Math.ceil(crossings[k] / RASTER_CM - 0.5));
      const c1 = Math.min(cols - 1, Math.ceil(crossings[k + 1] / RASTER_CM - 0.5) - 1);
      if (c1 >= c0) cells.fill(colour, r * cols + c0, r * cols + c1 + 1);
    }
  }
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
  // A cell holds a byte; the validator allows 255 distinct colours, this guards arenas built in code.
  if (new Set([...palette, ...layers.map((s) => s.colour)]).size > 256) throw new Error(`arena ${arena.name} has more than 256 colours`);

  for (const shape of layers) {
    const colour = indexOf(shape.colour);
    if (shape.shape === 'rect') paintRect(cells, cols, rows, shape, colour);
    else paintPolygon(cells, cols, rows, shape.points, colour);
  }

  function colourAt(x, y) {
    const c = Math.floor(x * PER_RASTER_CM);
    const r = Math.floor(y * PER_RASTER_CM);
    if (c < 0 || r < 0 || c >= cols || r >= rows) return outside;
    return cells[r * cols + c];
  }

  return { palette, colourAt };
}

module.exports = { createFloorMap };
