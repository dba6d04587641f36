'use strict';
// The CLI's named inputs, with one rule for every command (README, "Command line"):
// an arena *name* that is not built in is a usage error (exit 2, with the names); a *file*
// (program, grammar, arena) that does not exist is an input error (exit 1): "cannot read <what>
// file '<path>': no such file".
const fs = require('fs');
const { UsageError } = require('./args');
const { builtInNames } = require('../sim/arenas');
const { loadArena } = require('../sim/arenas/load-node');
const { readInput, userError } = require('../blocks/read-input-node');

// A path names a file; a bare word (maze1, santa-fe) names something built in or shipped.
const looksLikePath = (text) => /[/\\]|\.[A-Za-z0-9]+$/.test(text);

/** --arena: a built-in arena name or an arena file. */
function arenaArg(nameOrFile, flag = '--arena') {
  if (!builtInNames().includes(nameOrFile) && !fs.existsSync(nameOrFile)) {
    if (!looksLikePath(nameOrFile)) {
      throw new UsageError(`${flag}: no built-in arena is called '${nameOrFile}'; the arenas are ${builtInNames().join(', ')} (or give an arena file)`);
    }
    throw userError(`${flag}: cannot read arena file '${nameOrFile}': no such file`);
  }
  return loadArena(nameOrFile);
}

/** --grammar: a path must exist; a bare word may also be a shipped grammar (files-node says which). */
function grammarArg(nameOrFile, flag = '--grammar') {
  if (looksLikePath(nameOrFile) && !fs.existsSync(nameOrFile)) throw userError(`${flag}: cannot read grammar file '${nameOrFile}': no such file`);
  return nameOrFile;
}

/** A program file or '-' (stdin) → {text, name}. */
function programArg(source, io) {
  return readInput(source, io, 'program');
}

/** `--start x,y,heading` → a pose; heading may be left out (0). */
function startArg(text) {
  const parts = text.split(',').map((p) => p.trim());
  const numbers = parts.map(Number);
  if (parts.length < 2 || parts.length > 3 || parts.some((p) => p === '') || numbers.some((n) => !Number.isFinite(n))) {
    throw new UsageError(`--start expects x,y or x,y,heading in cm and degrees (e.g. 30,15,0), got '${text}'`);
  }
  return { x: numbers[0], y: numbers[1], heading: numbers[2] || 0 };
}

/**
 * Every `--start` of a command that places several robots in a continuous arena, parsed and
 * checked as the app checks a start typed in (sim/free-start.js): the body must stand inside
 * the arena, touching no wall or obstacle (else a run or an emulated brick began inside one).
 */
function startsArg(texts, arena, profile, noun = 'robot') {
  const starts = texts.map(startArg);
  if (starts.length === 0 || arena.kind !== 'continuous') return starts; // a grid arena is refused where robots are placed
  const { clearOfWalls } = require('../sim/free-start'); // matter-js: only when a start is given
  starts.forEach((start, i) => {
    if (clearOfWalls(arena, profile, start)) return;
    const r = profile.bodyRadiusCm;
    const inside = start.x >= r && start.y >= r && start.x <= arena.width - r && start.y <= arena.height - r;
    throw new UsageError(`--start '${texts[i]}' (${noun} ${i + 1}): a body of ${r} cm radius there ${inside ? 'touches a wall or an obstacle' : `is not inside ${arena.title} (${arena.width} × ${arena.height} cm)`}; give a pose where it stands free`);
  });
  return starts;
}

module.exports = { arenaArg, grammarArg, programArg, startsArg };
