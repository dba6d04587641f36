'use strict';
// Validates an arena document (docs/arena-format.md) and returns it normalised: every optional
// field filled with its default, so the world, the drawing and the NXT twin never guess.
// Each problem is an ArenaError naming the file and the JSON path of the field.
const { ArenaError } = require('../errors');
const { DEFAULT_PROFILE } = require('../profile');
const { canonicalColourName } = require('../../lang/colours');
const { describeJsonError } = require('../../lang/json-problem');
const { ARENA } = require('../limits');

const FORMAT = 'evobot-arena';
const VERSION = 1;
const NAME_PATTERN = /^[a-z0-9-]+$/;
const HEX_COLOUR = /^#[0-9a-f]{6}$/i;
const GRID_CELLS = '#.FSGE';
const TOP_LEVEL_FIELDS = ['format', 'version', 'name', 'title', 'description', 'kind', 'width', 'height',
  'cellSize', 'floor', 'boundary', 'wrap', 'regions', 'walls', 'obstacles', 'goal', 'start', 'grid'];
// Colours of things whose shape gives none (the drawing uses the same ones).
const DEFAULT_COLOURS = Object.freeze({ floor: 'white', wall: 'green', obstacle: 'grey', goal: 'yellow', boundary: 'red' });

function describe(value) {
  if (value === undefined) return 'nothing';
  if (Array.isArray(value)) return 'a list';
  if (value === null) return 'null';
  if (typeof value === 'object') return 'an object';
  return JSON.stringify(value);
}

/** A checker bound to one file: each method returns the valid value or throws an ArenaError. */
function checkerFor(fileName) {
  const fail = (path, problem) => { throw new ArenaError(fileName, path, problem); };
  const check = {
    fail,
    number(value, path, { positive = false, integer = false, min, max } = {}) {
      const ok = typeof value === 'number' && Number.isFinite(value) && (!integer || Number.isInteger(value));
      const kind = `${positive ? 'positive ' : ''}${integer ? 'whole number' : 'number'}`;
      if (!ok || (positive && value <= 0)) fail(path, `expected a ${kind}, got ${describe(value)}`);
      if (min !== undefined && value < min) fail(path, `expected at least ${min}, got ${value}`);
      if (max !== undefined && value > max) fail(path, `expected at most ${max}, got ${value}`);
      return value;
    },
    string(value, path) {
      if (typeof value !== 'string') fail(path, `expected a string, got ${describe(value)}`);
      return value;
    },
    colour(value, path) {
      if (typeof value === 'string') {
        const name = value.trim().toLowerCase();
        if (HEX_COLOUR.test(name)) return name;
        const canonical = canonicalColourName(name);
        if (canonical && Object.prototype.hasOwnProperty.call(DEFAULT_PROFILE.colourTable, canonical)) return canonical;
      }
      const names = Object.keys(DEFAULT_PROFILE.colourTable).join(', ');
      return fail(path, `expected a colour ("#rrggbb" or one of ${names}), got ${describe(value)}`);
    },
    list(value, path) {
      if (!Array.isArray(value)) fail(path, `expected a list, got ${describe(value)}`);
      return value;
    },
    object(value, path) {
      if (!value || typeof value !== 'object' || Array.isArray(value)) fail(path, `expected an object, got ${describe(value)}`);
      return value;
    },
  };
  return check;
}

const coordinate = (check, value, path) => check.number(value, path, { min: -ARENA.maxCoordinateCm, max: ARENA.maxCoordinateCm });

function validateShape(check, shape, path, defaultColour) {
  check.object(shape, path);
  const colour = shape.colour === undefined ? defaultColour : check.colour(shape.colour, `${path}.colour`);
  if (shape.shape === 'rect') {
    return {
      shape: 'rect',
      x: coordinate(check, shape.x, `${path}.x`),
      y: coordinate(check, shape.y, `${path}.y`),
      w: check.number(shape.w, `${path}.w`, { positive: true, max: ARENA.maxCoordinateCm }),
      h: check.number(shape.h, `${path}.h`, { positive: true, max: ARENA.maxCoordinateCm }),
      colour,
    };
  }
  if (shape.shape === 'polygon') {
    const points = check.list(shape.points, `${path}.points`);
    if (points.length < 3) check.fail(`${path}.points`, `expected 3 or more points, got ${points.length}`);
    return {
      shape: 'polygon',
      points: points.map((point, i) => {
        const where = `${path}.points[${i}]`;
        if (!Array.isArray(point) || point.length !== 2) check.fail(where, `expected [x, y], got ${describe(point)}`);
        return [coordinate(check, point[0], `${where}[0]`), coordinate(check, point[1], `${where}[1]`)];
      }),
      colour,
    };
  }
  return check.fail(`${path}.shape`, `expected "rect" or "polygon", got ${describe(shape.shape)}`);
}

function validateShapes(check, value, path, defaultColour) {
  if (value === undefined) return [];
  return check.list(value, path).map((shape, i) => validateShape(check, shape, `${path}[${i}]`, defaultColour));
}

function validateGrid(check, rows, width, height) {
  check.list(rows, 'grid');
  if (rows.length !== height) check.fail('grid', `expected ${height} rows (the height), got ${rows.length}`);
  rows.forEach((row, y) => {
    check.string(row, `grid[${y}]`);
    if (row.length !== width) check.fail(`grid[${y}]`, `expected ${width} cells (the width), got ${row.length}`);
    for (let x = 0; x < row.length; x += 1) {
      if (!GRID_CELLS.includes(row[x])) {
        check.fail(`grid[${y}]`, `column ${x}: expected one of ${GRID_CELLS.split('').join(' ')}, got ${JSON.stringify(row[x])}`);
      }
    }
  });
  return rows.slice();
}

function validateStart(check, value, arena) {
  const starts = check.list(value, 'start');
  if (starts.length === 0) check.fail('start', 'expected at least one start pose');
  if (starts.length > ARENA.maxStarts) check.fail('start', `expected at most ${ARENA.maxStarts} start poses, got ${starts.length}`);
  const maxX = arena.kind === 'grid' ? arena.width - 1 : arena.width;
  const maxY = arena.kind === 'grid' ? arena.height - 1 : arena.height;
  return starts.map((pose, i) => {
    const path = `start[${i}]`;
    check.object(pose, path);
    const integer = arena.kind === 'grid';
    const start = {
      x: check.number(pose.x, `${path}.x`, { integer, min: 0, max: maxX }),
      y: check.number(pose.y, `${path}.y`, { integer, min: 0, max: maxY }),
      heading: pose.heading === undefined ? 0 : check.number(pose.heading, `${path}.heading`, { min: -ARENA.maxHeading, max: ARENA.maxHeading }),
    };
    if (arena.kind === 'grid') {
      if (start.heading % 90 !== 0) check.fail(`${path}.heading`, `expected a multiple of 90 on a grid, got ${start.heading}`);
      if (arena.grid[start.y][start.x] === '#') check.fail(path, `starts inside a wall at column ${start.x}, row ${start.y}`);
    }
    return start;
  });
}

/** What the simulator can hold: shapes, polygon points and distinct colours (sim/limits.js). */
function checkSizes(check, arena) {
  const shapes = [...arena.regions, ...arena.walls, ...arena.obstacles, ...(arena.goal ? [arena.goal] : [])];
  if (shapes.length > ARENA.maxShapes) {
    check.fail('', `expected at most ${ARENA.maxShapes} shapes (regions, walls, obstacles and goal), got ${shapes.length}`);
  }
  const points = shapes.reduce((n, s) => n + (s.points ? s.points.length : 0), 0);
  if (points > ARENA.maxPolygonPoints) check.fail('', `expected at most ${ARENA.maxPolygonPoints} polygon points in all, got ${points}`);
  const colours = new Set([arena.floor, ...(arena.boundary ? [arena.boundary.colour] : []), ...shapes.map((s) => s.colour)]);
  if (colours.size > ARENA.maxColours) check.fail('', `expected at most ${ARENA.maxColours} different colours, got ${colours.size}`);
}

/**
 * @param {object} doc       the parsed JSON document
 * @param {string} fileName  named in every error
 * @returns {object} the normalised arena
 */
function validateArena(doc, fileName = 'arena') {
  const check = checkerFor(fileName);
  check.object(doc, '');
  for (const key of Object.keys(doc)) {
    if (!TOP_LEVEL_FIELDS.includes(key)) check.fail(key, `unknown field (expected one of ${TOP_LEVEL_FIELDS.join(', ')})`);
  }
  if (doc.format !== FORMAT) check.fail('format', `expected "${FORMAT}", got ${describe(doc.format)}`);
  check.number(doc.version, 'version', { positive: true, integer: true });
  if (doc.version > VERSION) {
    check.fail('version', `arena format version ${doc.version} is newer than this Evobot Studio reads (${VERSION}); please update`);
  }
  const name = check.string(doc.name, 'name');
  if (!NAME_PATTERN.test(name)) check.fail('name', `expected lower-case letters, digits and '-', got ${describe(name)}`);
  if (doc.kind !== 'continuous' && doc.kind !== 'grid') check.fail('kind', `expected "continuous" or "grid", got ${describe(doc.kind)}`);
  const grid = doc.kind === 'grid';
  const arena = {
    format: FORMAT,
    version: VERSION,
    name,
    title: doc.title === undefined ? name : check.string(doc.title, 'title'),
    description: doc.description === undefined ? '' : check.string(doc.description, 'description'),
    kind: doc.kind,
    width: check.number(doc.width, 'width', { positive: true, integer: grid, max: grid ? ARENA.maxGridSide : ARENA.maxSideCm }),
    height: check.number(doc.height, 'height', { positive: true, integer: grid, max: grid ? ARENA.maxGridSide : ARENA.maxSideCm }),
    cellSize: check.number(doc.cellSize, 'cellSize', { positive: true, min: ARENA.minCellSizeCm, max: ARENA.maxCellSizeCm }),
    floor: doc.floor === undefined ? DEFAULT_COLOURS.floor : check.colour(doc.floor, 'floor'),
    boundary: null,
    wrap: false,
    regions: validateShapes(check, doc.regions, 'regions', DEFAULT_COLOURS.floor),
    walls: validateShapes(check, doc.walls, 'walls', DEFAULT_COLOURS.wall),
    obstacles: validateShapes(check, doc.obstacles, 'obstacles', DEFAULT_COLOURS.obstacle),
    goal: doc.goal === undefined || doc.goal === null ? null : validateShape(check, doc.goal, 'goal', DEFAULT_COLOURS.goal),
  };
  if (doc.boundary !== undefined && doc.boundary !== null) {
    check.object(doc.boundary, 'boundary');
    const colour = doc.boundary.colour === undefined ? DEFAULT_COLOURS.boundary : check.colour(doc.boundary.colour, 'boundary.colour');
    arena.boundary = { colour };
  }
  if (doc.wrap !== undefined) {
    if (typeof doc.wrap !== 'boolean') check.fail('wrap', `expected true or false, got ${describe(doc.wrap)}`);
    // A continuous wrap would need rays and sweeps across the seam; only the grid worlds wrap.
    if (doc.wrap && !grid) check.fail('wrap', 'wrapping is supported on grid arenas only');
    arena.wrap = doc.wrap;
  }
  if (grid) {
    arena.grid = validateGrid(check, doc.grid, arena.width, arena.height);
  } else if (doc.grid !== undefined) {
    check.fail('grid', 'only a "grid" arena has a grid');
  }
  checkSizes(check, arena);
  arena.start = validateStart(check, doc.start, arena);
  return arena;
}

/** Parses arena JSON text; a syntax error names the file, line and column. */
function parseArenaText(text, fileName = 'arena') {
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (err) {
    throw new ArenaError(fileName, '', describeJsonError(text, err).text);
  }
  return validateArena(doc, fileName);
}

module.exports = { validateArena, parseArenaText, DEFAULT_COLOURS, FORMAT, VERSION };
