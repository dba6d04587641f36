'use strict';
// What a world's drive() reports, as bits (no allocation on the runner's hot path).
const MOVED = 1; // the body moved at all
const BUMPED = 2; // a wall stopped it short (either direction)
const PRESSED = 4; // moving forwards, the front bumper is pressed at the end: what a bump counts

module.exports = { MOVED, BUMPED, PRESSED };
