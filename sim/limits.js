'use strict';
// The simulator's bounds on what it is given, in one place so the CLI, the app, the arena
// validator and the fuzz script refuse the same values. Each keeps an input from exhausting
// memory or time; each is far beyond what a real arena or run needs.

// An episode's per-step buffers take ~14 bytes a step: a million steps is 14 MB.
const MAX_STEPS = 1000000;

// Arenas (sim/arenas/validate.js). The floor is rasterised at 1 cm, one byte a square cm: 10 m a
// side is 1 MB, and each shape paints at most that. A palette index is a byte: 255 colours.
const ARENA = Object.freeze({
  maxSideCm: 1000, // continuous width and height (the built-in mazes are 2-3 m)
  maxGridSide: 500, // grid width and height in cells (Los Altos is 100)
  minCellSizeCm: 1, // the visit grid is then at most 1000 × 1000 cells
  maxCellSizeCm: 1000,
  maxShapes: 1000, // regions, walls, obstacles and the goal together
  maxPolygonPoints: 10000, // over all polygons
  maxCoordinateCm: 100000, // a shape may reach past the edge, not to infinity
  maxStarts: 1000,
  maxHeading: 3600,
  maxColours: 255, // distinct colours: floor, boundary and shapes
});

module.exports = { MAX_STEPS, ARENA };
