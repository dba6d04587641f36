'use strict';
// The Robot contract: what a back-end (the simulator, the tethered NXT, the NXC generator) hands
// the one program loop (sim/run-program.js). A robot's `primitives` maps every entry of
// lang/primitives.js, by canonical name, to its implementation: actions take the argument
// (undefined when left out) and may return a promise on an asynchronous robot; reporters answer
// synchronously (the machine senses during next()). A map with a missing or an extra name is a
// programming error, caught when the robot is made, so a new word cannot be half-wired.
const { PRIMITIVES } = require('./primitives');

const NAMES = new Set(PRIMITIVES.map((p) => p.name));

/** The language's words a primitive map lacks, and the names it has that the language does not. */
function contractGaps(map) {
  const keys = Object.keys(map);
  return {
    missing: [...NAMES].filter((name) => typeof map[name] !== 'function'),
    extra: keys.filter((key) => !NAMES.has(key)),
  };
}

/** Throws unless `map` implements exactly the language's primitives; returns it otherwise. */
function checkPrimitiveMap(map, backEnd) {
  const { missing, extra } = contractGaps(map);
  if (missing.length || extra.length) {
    const said = [missing.length ? `lacks ${missing.join(', ')}` : '', extra.length ? `has words the language does not: ${extra.join(', ')}` : ''];
    throw new Error(`${backEnd}'s primitive map ${said.filter(Boolean).join('; ')} (lang/primitives.js is the list)`);
  }
  return map;
}

// A primitive map may carry, under this key, act(word, arg): every action by its word
// (lang/primitives.js's index; IDLE_WORD is the robot's idle) as the map does it, in one
// function, which the step loop then calls (one call per step that the JIT can inline, not any
// of a dozen). It is not enumerable, so a map copied with its entries changed does not carry it.
const ACT_BY_WORD = Symbol('act(word, arg)');

/** Attaches act to a primitive map (see ACT_BY_WORD); returns the map. */
function withActByWord(map, act) {
  Object.defineProperty(map, ACT_BY_WORD, { value: act, enumerable: false });
  return map;
}

module.exports = { contractGaps, checkPrimitiveMap, ACT_BY_WORD, withActByWord };
