'use strict';
// A grid arena (Santa Fe, Los Altos Hills, Hampton Court, Chevening): the agent stands on a cell
// (pose x = column, y = row) and faces east, north, west or south. `forward` moves one cell (a
// wall or an open edge blocks it: a bump), turns are multiples of 90° (`left` is a true left on
// the printed map: from east to north, row − 1), moving onto food eats it, `food-ahead?` looks
// one cell ahead. Pure integer state: the evolver's fast path.
const { readingOf, createColourClassifier } = require('./colour-sensor');
const { approximateRgb } = require('../lang/approximate-rgb');
const { createRng } = require('./rng');
const { MOVED, BUMPED, PRESSED } = require('./motion-codes');

const WALL = 1;
const FOOD = 2;
const GOAL = 4;
// Colours the sensor reads on each kind of cell (food eaten leaves bare floor).
const CELL_COLOURS = Object.freeze({ wall: 'green', floor: 'white', food: 'brown', goal: 'yellow' });
const DIRS = [[1, 0], [0, -1], [-1, 0], [0, 1]]; // east, north, west, south (heading / 90)

function roundSymmetric(v) {
  return v < 0 ? -Math.round(-v) : Math.round(v);
}

function createGridWorld(arena, profile, { seed = 0 } = {}) {
  const { width, height, wrap } = arena;
  const cells = new Uint8Array(width * height);
  arena.grid.forEach((row, y) => {
    for (let x = 0; x < width; x += 1) {
      const ch = row[x];
      cells[y * width + x] = ch === '#' ? WALL : ch === 'F' ? FOOD : ch === 'G' ? GOAL : 0;
    }
  });
  const foodTotal = cells.reduce((n, c) => n + (c === FOOD ? 1 : 0), 0);
  const food = new Uint8Array(width * height);
  const classifier = createColourClassifier(profile);
  const readingFor = Object.fromEntries(Object.entries(CELL_COLOURS).map(([k, c]) => [k, readingOf(c, profile)]));
  const visits = { width, height, counts: new Uint32Array(width * height) };
  const noise = profile.noise;
  const noisy = noise.distanceCm > 0 || noise.colourRgb > 0;
  const maxRange = profile.ultrasonicMaxCm;

  // The pose is a cell index and a heading; `ahead[cell * 4 + dir]` is the cell one step on (wrapped
  // on a torus) or −1 past an open edge, so a step is one table read, not a modulo or two.
  const ahead = new Int32Array(width * height * 4);
  for (let cy = 0; cy < height; cy += 1) {
    for (let cx = 0; cx < width; cx += 1) {
      for (let d = 0; d < 4; d += 1) ahead[(cy * width + cx) * 4 + d] = neighbourOf(cx, cy, d);
    }
  }
  const foodAtStart = food.map((_, i) => (cells[i] === FOOD ? 1 : 0));

  let rng;
  let cell;
  let dir;
  let eaten;

  /** The cell index one step from (cx, cy) in direction d, or −1 past an open edge. */
  function neighbourOf(cx, cy, d) {
    let nx = cx + DIRS[d][0];
    let ny = cy + DIRS[d][1];
    if (wrap) {
      nx = (nx + width) % width;
      ny = (ny + height) % height;
    } else if (nx < 0 || ny < 0 || nx >= width || ny >= height) {
      return -1;
    }
    return ny * width + nx;
  }

  function setPose(pose) {
    cell = pose.y * width + pose.x;
    dir = ((roundSymmetric(pose.heading / 90) % 4) + 4) % 4;
  }

  function reset({ seed: newSeed = seed } = {}) {
    rng = createRng(newSeed);
    visits.counts.fill(0);
    food.set(foodAtStart);
    eaten = 0;
    setPose(arena.start[Math.abs(Math.trunc(newSeed)) % arena.start.length]);
  }

  /** One cell per call whatever the distance asked (the grid's unit of motion); negative = backwards. */
  function drive(cm) {
    if (cm === 0) return 0;
    const next = ahead[cell * 4 + (cm < 0 ? (dir + 2) & 3 : dir)];
    // Blocked going forwards, the front bumper meets the wall; going backwards nothing feels it.
    if (next < 0 || cells[next] === WALL) return cm > 0 ? BUMPED | PRESSED : BUMPED;
    cell = next;
    if (food[next] === 1) {
      food[next] = 0;
      eaten += 1;
    }
    return MOVED;
  }

  function advance(cm) {
    const code = drive(cm);
    return { moved: code & MOVED ? Math.sign(cm) : 0, bumped: (code & BUMPED) !== 0 };
  }

  /** `forward-until-bump`: cell by cell until blocked, at most maxCm worth of cells. */
  function driveUntilBump(maxCm) {
    let moved = 0;
    for (let n = Math.floor(maxCm / arena.cellSize); n > 0; n -= 1) {
      const code = drive(1);
      if (code & BUMPED) return moved | code;
      moved = MOVED;
    }
    return moved;
  }

  function rotate(deg) {
    dir = (((dir + roundSymmetric(deg / 90)) % 4) + 4) % 4;
  }

  function cellKind(index) {
    if (index < 0 || cells[index] === WALL) return 'wall';
    if (food[index] === 1) return 'food';
    return cells[index] === GOAL ? 'goal' : 'floor';
  }

  function reading(index, exact = false) {
    const rgb = readingFor[cellKind(index)];
    if (exact || noise.colourRgb <= 0) return rgb;
    return rgb.map((c) => Math.max(0, Math.min(255, Math.round(c + (2 * rng.next() - 1) * noise.colourRgb))));
  }

  /** Free cells ahead before a wall or an open edge, in cm (cellSize each), capped at the sensor's range. */
  function distanceCm(exact = false) {
    let free = 0;
    for (let at = cell; ;) {
      const next = ahead[at * 4 + dir];
      if (next < 0 || cells[next] === WALL) break;
      free += 1;
      if (free * arena.cellSize >= maxRange || free >= width * height) return maxRange;
      at = next;
    }
    const d = Math.min(maxRange, free * arena.cellSize);
    if (exact || noise.distanceCm <= 0) return d;
    return Math.max(0, Math.min(maxRange, Math.round(d + (2 * rng.next() - 1) * noise.distanceCm)));
  }

  function bumped() {
    const next = ahead[cell * 4 + dir];
    return next < 0 || cells[next] === WALL;
  }

  const counts = visits.counts;
  function markVisit() {
    counts[cell] += 1;
    return cell;
  }

  reset({ seed });

  const cellAhead = () => ahead[cell * 4 + dir];
  function foodAhead() {
    const next = ahead[cell * 4 + dir];
    return next >= 0 && food[next] === 1;
  }
  return {
    arena,
    profile,
    kind: 'grid',
    noisy,
    visits,
    get pose() { return { x: cell % width, y: Math.floor(cell / width), heading: dir * 90 }; },
    set pose(pose) { setPose(pose); },
    // The cycle detector compares poses only for equality: the cell stands for (x, y).
    poseKey: () => [cell, dir, 0],
    readPoseKey(out) { out[0] = cell; out[1] = dir; out[2] = 0; },
    poseKeyIs(key) { return cell === key[0] && dir === key[1] && key[2] === 0; },
    advance,
    drive,
    driveUntilBump,
    rotate,
    reset,
    distanceCm,
    bumped,
    colourAheadMatches: (target) => classifier.matches(reading(cellAhead()), target),
    colourName: () => classifier.classify(reading(cell)),
    colourNumber: () => {
      const rgb = reading(cell);
      return approximateRgb(rgb[0], rgb[1], rgb[2]);
    },
    goalReached: () => cells[cell] === GOAL,
    foodAhead,
    foodEaten: () => eaten,
    foodLeft: () => foodTotal - eaten,
    foodTotal,
    markVisit,
    randomDraws: () => rng.draws(),
    // For the evolver's fast path (grid-ant.js), which moves the ant on these tables itself.
    antTables: { ahead, cells, food, wall: WALL, goal: GOAL },
    antState: () => [cell, dir, eaten],
    setAntState(atCell, heading, eatenSoFar) {
      cell = atCell;
      dir = heading;
      eaten = eatenSoFar;
    },
    /** Every sensor at once; `exact`: without noise, drawing nothing (see continuous-world.js). */
    sense({ exact = false } = {}) {
      const here = reading(cell, exact);
      const front = reading(cellAhead(), exact);
      return {
        distanceCm: distanceCm(exact),
        colour: { r: here[0], g: here[1], b: here[2], name: classifier.classify(here) },
        colourAhead: { r: front[0], g: front[1], b: front[2], name: classifier.classify(front) },
        bump: bumped(),
        goalReached: cells[cell] === GOAL,
        foodAhead: foodAhead(),
      };
    },
  };
}

module.exports = { createGridWorld, CELL_COLOURS };
