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

/** An outline `width` world units wide, kept between 1 and 4 px so it reads at any zoom. */
function outlineWidth(transform, width) {
  return Math.min(transform.px(4), Math.max(transform.px(1), transform.toCanvasLength(width)));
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
    outlineWidth: outlineWidth(transform, 0.6),
    dash: [transform.px(6), transform.px(4)],
  });
  const centre = shapeCentre(goal);
  const at = transform.worldToCanvas(centre.x, centre.y);
  drawFinishFlag(ctx, at.x, at.y, Math.min(transform.toCanvasLength(centre.size) * 0.6, transform.px(40)));
}

function drawSolids(ctx, shapes, transform, defaultColour) {
  for (const shape of shapes || []) {
    const colour = shape.colour || defaultColour;
    fillShape(ctx, shape, transform, colour, { outline: shade(colour, 0.4), outlineWidth: outlineWidth(transform, 0.4) });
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

/** [col, row] of every cell of a grid world holding `symbol` (none in a continuous arena). */
function cellsOf(arena, symbol) {
  const cells = [];
  if (arena.kind !== 'grid') return cells;
  arena.grid.forEach((line, row) => {
    for (let col = 0; col < line.length; col += 1) if (line[col] === symbol) cells.push([col, row]);
  });
  return cells;
}

/** Fills the cells' squares as one path: a maze has thousands of wall cells, and one fill has no seams. */
function fillCells(ctx, cells, transform, colour) {
  if (cells.length === 0) return;
  ctx.beginPath();
  for (const [col, row] of cells) {
    const cell = snappedRect(transform, col, row, 1, 1);
    ctx.rect(cell.x, cell.y, cell.width, cell.height);
  }
  ctx.fillStyle = cssColour(colour);
  ctx.fill();
}

/** Food as dots; food the path has walked over (`eatenCells`) as empty rings, so progress shows. */
function drawFood(ctx, cells, transform, eatenCells) {
  const radius = Math.max(transform.px(1), transform.toCanvasLength(0.3));
  const dots = cells.filter(([col, row]) => !eatenCells.has(`${col},${row}`));
  const rings = cells.filter(([col, row]) => eatenCells.has(`${col},${row}`));
  for (const [group, paint] of [[dots, () => ctx.fill()], [rings, () => ctx.stroke()]]) {
    if (group.length === 0) continue;
    ctx.beginPath();
    for (const [col, row] of group) {
      const centre = transform.worldToCanvas(col + 0.5, row + 0.5);
      ctx.moveTo(centre.x + radius, centre.y);
      ctx.arc(centre.x, centre.y, radius, 0, 2 * Math.PI);
    }
    ctx.fillStyle = cssColour(DEFAULTS.food);
    ctx.strokeStyle = cssColour(DEFAULTS.food, 0.5);
    ctx.lineWidth = Math.max(transform.px(1), transform.toCanvasLength(0.08));
    paint();
  }
}

/** Grid cells that belong under the heatmap: the entrance and the goal (with its flag). */
function drawGridFloor(ctx, arena, transform) {
  fillCells(ctx, cellsOf(arena, 'E'), transform, DEFAULTS.entrance);
  const goals = cellsOf(arena, 'G');
  fillCells(ctx, goals, transform, DEFAULTS.goal);
  for (const [col, row] of goals) {
    const centre = transform.worldToCanvas(col + 0.5, row + 0.5);
    drawFinishFlag(ctx, centre.x, centre.y, transform.toCanvasLength(0.9));
  }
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
  if (arena.kind === 'grid') drawGridFloor(ctx, arena, transform);
  if (arena.goal) drawGoalShape(ctx, arena.goal, transform);
}

/** Everything solid on top of the floor (and the heatmap): walls, obstacles, grid cells, boundary. */
function drawStructure(ctx, arena, transform, { grid = false, eatenCells = new Set() } = {}) {
  if (arena.kind === 'grid') {
    fillCells(ctx, cellsOf(arena, '#'), transform, DEFAULTS.wall);
    drawFood(ctx, cellsOf(arena, 'F'), transform, eatenCells);
  }
  drawSolids(ctx, arena.walls, transform, DEFAULTS.wall);
  drawSolids(ctx, arena.obstacles, transform, DEFAULTS.obstacle);
  if (grid) drawGridLines(ctx, arena, transform, arena.kind === 'grid' ? 1 : arena.cellSize);
  drawBoundary(ctx, arena, transform);
}

module.exports = { DEFAULTS, drawFloor, drawStructure, cellsOf };
