'use strict';
// A lower bound on the steps any robot needs from a layout's start to each goal patch: a breadth-
// first search over poses on a 1 cm grid with the four axis headings, where one step is a quarter
// or half turn or a move of up to 5 cm (a step, or one cut short by a wall), keeping the body
// clear of walls and boundary. It allows everything the simulated robot can do (and a little
// more), so no program does better; a goal with a short route is one GE will find a short way to.
const STEP = 5;
const BODY = 7.5; // body radius 8 cm, less half a grid cell: the grid point may be 0.5 cm off the pose
const DIRS = [[1, 0], [0, -1], [-1, 0], [0, 1]]; // headings 0, 90, 180, 270 (y grows down)

/** 1 where a body centre on the 1 cm grid point is clear of the walls and boundary. */
function freeGrid(layout, n) {
  const free = new Uint8Array(n * n);
  const lo = Math.ceil(BODY);
  const hi = Math.floor(layout.size - BODY);
  for (let y = lo; y <= hi; y++) free.fill(1, y * n + lo, y * n + hi + 1);
  for (const w of layout.walls) {
    for (let y = Math.max(0, Math.floor(w.y - BODY)); y <= Math.min(n - 1, Math.ceil(w.y + w.h + BODY)); y++) {
      for (let x = Math.max(0, Math.floor(w.x - BODY)); x <= Math.min(n - 1, Math.ceil(w.x + w.w + BODY)); x++) {
        if (Math.hypot(Math.max(w.x - x, 0, x - (w.x + w.w)), Math.max(w.y - y, 0, y - (w.y + w.h))) < BODY) free[y * n + x] = 0;
      }
    }
  }
  return free;
}

/** Steps from the start to every grid point (the fewest over headings; -1: unreachable). */
function routeMap(layout) {
  const n = layout.size + 1;
  const free = freeGrid(layout, n);
  const dist = new Int32Array(n * n * 4).fill(-1);
  const best = new Int32Array(n * n).fill(-1);
  const start = (Math.round(layout.start.y) * n + Math.round(layout.start.x)) * 4 + (Math.round(layout.start.heading / 90) % 4);
  let frontier = [start];
  dist[start] = 0;
  best[(start - (start % 4)) / 4] = 0;
  for (let steps = 1; frontier.length; steps++) {
    const next = [];
    const visit = (state) => {
      if (dist[state] >= 0) return;
      dist[state] = steps;
      const cell = (state - (state % 4)) / 4;
      if (best[cell] < 0) best[cell] = steps;
      next.push(state);
    };
    for (const s of frontier) {
      const d = s % 4;
      const cell = (s - d) / 4;
      const x = cell % n;
      const y = (cell - x) / n;
      for (const e of [1, 2, 3]) visit(cell * 4 + ((d + e) % 4));
      const [dx, dy] = DIRS[d];
      for (let k = 1; k <= STEP; k++) {
        const fx = x + k * dx;
        const fy = y + k * dy;
        if (fx < 0 || fy < 0 || fx >= n || fy >= n || !free[fy * n + fx]) break;
        visit((fy * n + fx) * 4 + d);
      }
    }
    frontier = next;
  }
  return { n, best };
}

/** The fewest steps to a goal rectangle {x, y, w, h} on a route map, or Infinity. */
function stepsTo({ n, best }, goal) {
  let fewest = Infinity;
  for (let y = Math.ceil(goal.y); y < goal.y + goal.h && y < n; y++) {
    for (let x = Math.ceil(goal.x); x < goal.x + goal.w && x < n; x++) {
      const s = best[y * n + x];
      if (s >= 0 && s < fewest) fewest = s;
    }
  }
  return fewest;
}

const shortestRoute = (layout, goal) => stepsTo(routeMap(layout), goal);

module.exports = { routeMap, stepsTo, shortestRoute };
