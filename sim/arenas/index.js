'use strict';
// The built-in arenas and the loader for arena documents. Built-ins are validated the first
// time they are asked for, like any user file, and cached (frozen: callers must not edit them).
const { validateArena, parseArenaText } = require('./validate');
const { trailArena, mazeArena } = require('./grid-worlds');
const { ArenaError } = require('../errors');

const BUILT_IN = Object.freeze({
  maze1: () => require('./builtin/maze1.json'),
  maze2: () => require('./builtin/maze2.json'),
  maze3: () => require('./builtin/maze3.json'),
  colour: () => require('./builtin/colour.json'),
  line: () => require('./builtin/line.js'),
  'santa-fe': () => trailArena({
    name: 'santa-fe',
    title: 'Santa Fe trail',
    description: "Koza's artificial-ant trail: 89 food on a 32×32 toroidal grid; the ant starts top-left facing east.",
    rows: require('./worlds/santa-fe.js'),
  }),
  'los-altos': () => trailArena({
    name: 'los-altos',
    title: 'Los Altos Hills trail',
    description: 'The harder ant trail as ECJ, GEVA and libGE ship it: 156 food on a 100×100 toroidal grid.',
    rows: require('./worlds/los-altos.js'),
  }),
  'hampton-court': () => mazeArena({
    name: 'hampton-court',
    title: 'Hampton Court maze',
    description: 'The hedge maze (2 cells per maze cell); from the entrance to the goal in the centre.',
    rows: require('./worlds/hampton-court.js'),
  }),
  chevening: () => mazeArena({
    name: 'chevening',
    title: 'Chevening House maze',
    description: 'A multiply connected maze: wall following alone does not reach its centre.',
    rows: require('./worlds/chevening.js'),
  }),
});

const cache = new Map();

function deepFreeze(value) {
  if (value && typeof value === 'object') {
    Object.values(value).forEach(deepFreeze);
    Object.freeze(value);
  }
  return value;
}

/** The names of the built-in arenas, in the order the app lists them. */
function builtInNames() {
  return Object.keys(BUILT_IN);
}

/** A built-in arena, validated and frozen; an unknown name is a user-facing error listing the names. */
function getArena(name) {
  if (!Object.prototype.hasOwnProperty.call(BUILT_IN, name)) {
    const err = new Error(`unknown arena '${name}': expected one of ${builtInNames().join(', ')} or an arena file`);
    err.userFacing = true;
    throw err;
  }
  if (!cache.has(name)) cache.set(name, deepFreeze(validateArena(BUILT_IN[name](), `built-in arena ${name}`)));
  return cache.get(name);
}

/** [{name, title, width, height, kind}] for every built-in arena. */
function listArenas() {
  return builtInNames().map((name) => {
    const { title, width, height, kind } = getArena(name);
    return { name, title, width, height, kind };
  });
}

module.exports = { listArenas, getArena, builtInNames, validateArena, parseArenaText, ArenaError };
