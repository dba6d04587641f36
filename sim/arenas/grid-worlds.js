'use strict';
// Converts the benchmark worlds' plain-text grids (shared/spec/worlds, copied into ./worlds) into
// grid arenas. Two legends exist there: trails (`#` food, `.` trail gap, `-` empty; the ant
// starts at row 0, column 0 facing east on a toroidal grid) and mazes (`#` wall, `.` open,
// `E` entrance gap, `G` goal; the robot starts in the entrance facing into the maze).

const TRAIL_TO_ARENA = Object.freeze({ '#': 'F', '.': '.', '-': '.' });
const MAZE_TO_ARENA = Object.freeze({ '#': '#', '.': '.', E: 'E', G: 'G' });
const GRID_CELL_CM = 10;

function translateRows(rows, legend, name) {
  return rows.map((row, y) => row.split('').map((ch, x) => {
    const cell = legend[ch];
    if (cell === undefined) throw new Error(`built-in world ${name}: row ${y}, column ${x}: unexpected ${JSON.stringify(ch)}`);
    return cell;
  }).join(''));
}

function gridArena({ name, title, description, grid, wrap, start }) {
  return {
    format: 'evobot-arena',
    version: 1,
    name,
    title,
    description,
    kind: 'grid',
    width: grid[0].length,
    height: grid.length,
    cellSize: GRID_CELL_CM,
    wrap,
    grid,
    start: [start],
  };
}

function trailArena({ name, title, description, rows }) {
  const grid = translateRows(rows, TRAIL_TO_ARENA, name);
  return gridArena({ name, title, description, grid, wrap: true, start: { x: 0, y: 0, heading: 0 } });
}

/** The heading that points from an entrance gap in the outer wall into the maze. */
function headingInto(x, y, width, height) {
  if (y === height - 1) return 90;
  if (y === 0) return 270;
  if (x === 0) return 0;
  if (x === width - 1) return 180;
  throw new Error(`entrance at column ${x}, row ${y} is not in the outer wall`);
}

function mazeArena({ name, title, description, rows }) {
  const grid = translateRows(rows, MAZE_TO_ARENA, name);
  const y = grid.findIndex((row) => row.includes('E'));
  const x = grid[y].indexOf('E');
  const start = { x, y, heading: headingInto(x, y, grid[0].length, grid.length) };
  return gridArena({ name, title, description, grid, wrap: false, start });
}

module.exports = { trailArena, mazeArena };
