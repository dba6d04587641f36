'use strict';
// A line-following track: a 4 cm black line in the shape of a rounded rectangle on a white floor
// (a black rounded rectangle with a white one painted inside it). Corner arcs are computed once
// and rounded to 0.01 cm, so every engine sees the same polygon.

const WIDTH = 260;
const HEIGHT = 180;
const LINE_CM = 4;
const ARC_POINTS = 12;

function roundedRect(x0, y0, x1, y1, radius) {
  const corners = [[x1 - radius, y1 - radius, 0], [x0 + radius, y1 - radius, 90], [x0 + radius, y0 + radius, 180], [x1 - radius, y0 + radius, 270]];
  const points = [];
  for (const [cx, cy, from] of corners) {
    for (let i = 0; i <= ARC_POINTS; i += 1) {
      const a = ((from + (90 * i) / ARC_POINTS) * Math.PI) / 180;
      points.push([Math.round((cx + radius * Math.cos(a)) * 100) / 100, Math.round((cy + radius * Math.sin(a)) * 100) / 100]);
    }
  }
  return { shape: 'polygon', points };
}

module.exports = {
  format: 'evobot-arena',
  version: 1,
  name: 'line',
  title: 'Line track',
  description: 'A black line loop on a white floor, for line-following behaviours (thesis section 3.4).',
  kind: 'continuous',
  width: WIDTH,
  height: HEIGHT,
  cellSize: 5,
  floor: 'white',
  boundary: { colour: 'grey' },
  regions: [
    { ...roundedRect(30, 30, 230, 150, 45), colour: 'black' },
    { ...roundedRect(30 + LINE_CM, 30 + LINE_CM, 230 - LINE_CM, 150 - LINE_CM, 45 - LINE_CM), colour: 'white' },
  ],
  start: [{ x: 122, y: 148, heading: 0 }],
};
