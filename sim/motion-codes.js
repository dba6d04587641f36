'use strict';
// What a world's drive() reports, as bits (no allocation on the runner's hot path).
const MOVED = 1; // the body moved at all
const BUMPED = 2; // a wall stopped it short

module.exports = { MOVED, BUMPED };
