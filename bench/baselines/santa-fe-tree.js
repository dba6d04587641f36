'use strict';
// Baseline for the Santa Fe benchmark (not product code): the ant as GE libraries usually run it
// (PonyGE2's and GEVA's ant evaluate the phenotype as a tree): the text is split into tokens,
// built into a tree of nodes, and the tree is walked recursively, again and again, until the
// step budget is spent or the food is gone. move, left and right cost one step; food-ahead? none.
const DIRS = [[1, 0], [0, -1], [-1, 0], [0, 1]]; // east, north (y grows downwards), west, south

/** The tree of a Santa Fe phenotype: an array of nodes, each 'move' | 'left' | 'right' | {then, else}. */
function parseAnt(text) {
  const tokens = text.split(/\s+/).filter(Boolean);
  let at = 0;
  const expect = (token) => {
    if (tokens[at] !== token) throw new Error(`santa fe baseline: expected '${token}' at token ${at + 1}, got '${tokens[at]}'`);
    at += 1;
  };
  function block(closing) {
    const nodes = [];
    while (at < tokens.length && tokens[at] !== closing) {
      const token = tokens[at++];
      if (token === 'move' || token === 'left' || token === 'right') {
        nodes.push(token);
      } else if (token === 'ifelse') {
        expect('food-ahead?');
        expect('[');
        const then = block(']');
        expect(']');
        expect('[');
        const otherwise = block(']');
        expect(']');
        nodes.push({ then, else: otherwise });
      } else {
        throw new Error(`santa fe baseline: unknown token '${token}' at token ${at}`);
      }
    }
    return nodes;
  }
  return block(undefined);
}

/** A runner for one trail (a grid arena: rows of '.' and 'F', one start pose, wrapping edges). */
function createAntRunner(arena) {
  const { width, height } = arena;
  const trail = new Uint8Array(width * height);
  arena.grid.forEach((row, y) => { for (let x = 0; x < width; x += 1) trail[y * width + x] = row[x] === 'F' ? 1 : 0; });
  const foodTotal = trail.reduce((n, f) => n + f, 0);
  const start = arena.start[0];

  /** Food eaten by the program within `steps` steps. */
  return function run(program, steps) {
    const food = trail.slice();
    let x = start.x;
    let y = start.y;
    let dir = ((Math.round(start.heading / 90) % 4) + 4) % 4;
    let used = 0;
    let eaten = 0;
    const ahead = () => (((y + DIRS[dir][1]) + height) % height) * width + (((x + DIRS[dir][0]) + width) % width);
    const done = () => used >= steps || eaten === foodTotal;
    function walk(nodes) {
      for (const node of nodes) {
        if (done()) return;
        if (node === 'move') {
          const cell = ahead();
          x = cell % width;
          y = (cell - x) / width;
          if (food[cell] === 1) { food[cell] = 0; eaten += 1; }
          used += 1;
        } else if (node === 'left') {
          dir = (dir + 1) % 4;
          used += 1;
        } else if (node === 'right') {
          dir = (dir + 3) % 4;
          used += 1;
        } else {
          walk(food[ahead()] === 1 ? node.then : node.else);
        }
      }
    }
    while (!done()) {
      const before = used;
      walk(program);
      if (used === before) used += 1; // a pass with no action idles one step, as the product's machine does
    }
    return eaten;
  };
}

module.exports = { parseAnt, createAntRunner };
