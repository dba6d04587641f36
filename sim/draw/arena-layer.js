'use strict';
// The static arena: floor, colour regions, goal, walls, obstacles, boundary, and grid worlds.
const { cssColour, shade } = require('./palette');
const { traceShape, shapeCentre } = require('./shapes');
const { arenaExtent, snappedRect } = require('./transform');

const DEFAULTS = Object.freeze({
  floor: 'white',
  wall: 'green',
  obstacle: 'grey',
  boundary: 'red',
  goal: 'yellow',
  food: [205, 120, 40],
  entrance: [190, 225, 245],
});

/** A chequered finish flag on a pole, centred on (x, y) in canvas px, `size` px tall. */
function drawFinishFlag(ctx, x, y, size) {
  if (size < 6) return;
  const poleX = x - size * 0.3;
  const top = y - size / 2;
  const square = size * 0.15;
  ctx.save();
  ctx.strokeStyle = '#333333';
  ctx.lineWidth = Math.max(1, size * 0.06);
  ctx.beginPath();
  ctx.moveTo(poleX, y + size / 2);
  ctx.lineTo(poleX, top);
  ctx.stroke();
  for (let row = 0; row < 3; row += 1) {
    for (let col = 0; col < 4; col += 1) {
      ctx.fillStyle = (row + col) % 2 === 0 ? '#1b1b1b' : '#ffffff';
      ctx.fillRect(poleX + col * square, top + row * square, square, square);
    }
  }
  ctx.strokeRect(poleX, top, 4 * square, 3 * square);
  ctx.restore();
}

function fillShape(ctx, shape, transform, colour, { outline, outlineWidth = 1, dash } = {}) {
  traceShape(ctx, shape, transform);
  ctx.fillStyle = cssColour(colour);
  ctx.fill();
  if (outline) {
    ctx.save();
    ctx.strokeStyle = cssColour(outline);
    ctx.lineWidth = outlineWidth;
    if (dash) ctx.setLineDash(dash);
    ctx.stroke();
    ctx.restore();
  }
}

function drawGoalShape(ctx, goal, transform) {
  const colour = goal.colour || DEFAULTS.goal;
  fillShape(ctx, goal, transform, colour, {
    outline: shade(colour, 0.45),
    outlineWidth: Math.max(transform.px(1.5), transform.scale * 0.6),
    dash: [transform.px(6), transform.px(4)],
  });
  const centre = shapeCentre(goal);
  const at = transform.worldToCanvas(centre.x, centre.y);
  drawFinishFlag(ctx, at.x, at.y, Math.min(transform.toCanvasLength(centre.size) * 0.6, transform.px(40)));
}

function drawSolids(ctx, shapes, transform, defaultColour) {
  for (const shape of shapes || []) {
    const colour = shape.colour || defaultColour;
    fillShape(ctx, shape, transform, colour, { outline: shade(colour, 0.4), outlineWidth: Math.max(transform.px(1), transform.scale * 0.4) });
  }
}

function drawBoundary(ctx, arena, transform) {
  if (!arena.boundary) return;
  const extent = arenaExtent(arena);
  const width = Math.max(transform.px(3), transform.toCanvasLength(arena.kind === 'grid' ? 0.2 : 2));
  const corner = transform.worldToCanvas(0, 0);
  ctx.save();
  ctx.strokeStyle = cssColour(arena.boundary.colour || DEFAULTS.boundary);
  ctx.lineWidth = width;
  ctx.strokeRect(corner.x + width / 2, corner.y + width / 2,
    transform.toCanvasLength(extent.width) - width, transform.toCanvasLength(extent.height) - width);
  ctx.restore();
}

/** One cell of a grid world; `eaten` food is drawn as an empty ring, so progress shows. */
function drawGridCell(ctx, symbol, col, row, transform, eaten) {
  const cell = snappedRect(transform, col, row, 1, 1);
  const size = transform.toCanvasLength(1);
  const centreX = cell.x + cell.width / 2;
  const centreY = cell.y + cell.height / 2;
  if (symbol === '#') {
    ctx.fillStyle = cssColour(DEFAULTS.wall);
    ctx.fillRect(cell.x, cell.y, cell.width, cell.height);
  } else if (symbol === 'G') {
    ctx.fillStyle = cssColour(DEFAULTS.goal);
    ctx.fillRect(cell.x, cell.y, cell.width, cell.height);
    drawFinishFlag(ctx, centreX, centreY, size * 0.9);
  } else if (symbol === 'E') {
    ctx.fillStyle = cssColour(DEFAULTS.entrance);
    ctx.fillRect(cell.x, cell.y, cell.width, cell.height);
  } else if (symbol === 'F') {
    ctx.beginPath();
    ctx.arc(centreX, centreY, Math.max(1, size * 0.3), 0, 2 * Math.PI);
    if (eaten) {
      ctx.strokeStyle = cssColour(DEFAULTS.food, 0.5);
      ctx.lineWidth = Math.max(1, size * 0.08);
      ctx.stroke();
    } else {
      ctx.fillStyle = cssColour(DEFAULTS.food);
      ctx.fill();
    }
  }
}

/** The grid cells whose symbol is one of `symbols` (floor-like cells go under the heatmap). */
function drawGridWorld(ctx, arena, transform, symbols, eatenCells = new Set()) {
  arena.grid.forEach((line, row) => {
    for (let col = 0; col < line.length; col += 1) {
      if (symbols.includes(line[col])) drawGridCell(ctx, line[col], col, row, transform, eatenCells.has(`${col},${row}`));
    }
  });
}

/** Faint lines every `step` world units, the cells of the visit-count grid. */
function drawGridLines(ctx, arena, transform, step) {
  const extent = arenaExtent(arena);
  if (transform.toCanvasLength(step) < transform.px(4)) return; // denser lines would turn the floor grey
  const origin = transform.worldToCanvas(0, 0);
  const far = transform.worldToCanvas(extent.width, extent.height);
  ctx.save();
  ctx.strokeStyle = 'rgba(0, 0, 0, 0.12)';
  ctx.lineWidth = transform.px(1);
  ctx.beginPath();
  for (let x = step; x < extent.width; x += step) {
    const px = Math.round(transform.worldToCanvas(x, 0).x) + 0.5;
    ctx.moveTo(px, origin.y);
    ctx.lineTo(px, far.y);
  }
  for (let y = step; y < extent.height; y += step) {
    const py = Math.round(transform.worldToCanvas(0, y).y) + 0.5;
    ctx.moveTo(origin.x, py);
    ctx.lineTo(far.x, py);
  }
  ctx.stroke();
  ctx.restore();
}

/** The floor alone; drawn first, the heatmap then goes over it and under everything solid. */
function drawFloor(ctx, arena, transform) {
  const extent = arenaExtent(arena);
  fillShape(ctx, { shape: 'rect', x: 0, y: 0, w: extent.width, h: extent.height }, transform, arena.floor || DEFAULTS.floor);
  for (const region of arena.regions || []) fillShape(ctx, region, transform, region.colour || DEFAULTS.floor);
  if (arena.kind === 'grid') drawGridWorld(ctx, arena, transform, 'GE');
  if (arena.goal) drawGoalShape(ctx, arena.goal, transform);
}

/** Everything solid on top of the floor (and the heatmap): walls, obstacles, grid cells, boundary. */
function drawStructure(ctx, arena, transform, { grid = false, eatenCells = new Set() } = {}) {
  if (arena.kind === 'grid') drawGridWorld(ctx, arena, transform, '#F', eatenCells);
  drawSolids(ctx, arena.walls, transform, DEFAULTS.wall);
  drawSolids(ctx, arena.obstacles, transform, DEFAULTS.obstacle);
  if (grid) drawGridLines(ctx, arena, transform, arena.kind === 'grid' ? 1 : arena.cellSize);
  drawBoundary(ctx, arena, transform);
}

module.exports = { DEFAULTS, drawFloor, drawStructure, drawFinishFlag };
