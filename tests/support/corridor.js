'use strict';
// The corridor the several-robot tests share (simulator, in-process bricks, bricks on ptys):
// 200 × 30 cm, red walls, two robots facing each other 140 cm apart on its centre line, so
// what they see and where they meet follow from the default profile's body.
const { makeProfile } = require('../../sim/profile');

const WEST_START = Object.freeze({ x: 30, y: 15, heading: 0 });
const EAST_START = Object.freeze({ x: 170, y: 15, heading: 180 });
/** The arena file's content (validate it, or write it to a file). */
const CORRIDOR = Object.freeze({
  format: 'evobot-arena', version: 1, name: 'corridor', kind: 'continuous', width: 200, height: 30, cellSize: 10,
  boundary: { colour: 'red' }, start: [WEST_START, EAST_START],
});
const BODY_RADIUS = makeProfile().bodyRadiusCm; // two bodies touch at twice this, centre to centre

module.exports = { CORRIDOR, WEST_START, EAST_START, BODY_RADIUS };
