'use strict';
// The live graph: the last readings of one monitor (the ultrasonic distance) as a line, newest
// on the right, on a fixed 0…max scale so a wall coming closer is seen as the line falling.

/** Keeps the last `capacity` numbers. */
function createSeries(capacity = 120) {
  const values = [];
  return {
    push(value) {
      values.push(value);
      if (values.length > capacity) values.shift();
    },
    clear: () => { values.length = 0; },
    get values() { return values.slice(); },
    capacity,
  };
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {number[]} values oldest first
 * @param {{width: number, height: number, capacity: number, max?: number}} box
 */
function drawSeries(ctx, values, { width, height, capacity, max = 255 }) {
  ctx.clearRect(0, 0, width, height);
  ctx.strokeStyle = '#d9def0';
  ctx.lineWidth = 1;
  for (const fraction of [0.25, 0.5, 0.75]) {
    ctx.beginPath();
    ctx.moveTo(0, Math.round(height * fraction) + 0.5);
    ctx.lineTo(width, Math.round(height * fraction) + 0.5);
    ctx.stroke();
  }
  if (values.length === 0) return;
  const dx = width / Math.max(1, capacity - 1);
  const x0 = width - (values.length - 1) * dx;
  const y = (v) => height - (Math.min(max, Math.max(0, v)) / max) * (height - 4) - 2;
  ctx.strokeStyle = '#5b4fe0';
  ctx.lineWidth = 2;
  ctx.beginPath();
  values.forEach((v, i) => (i === 0 ? ctx.moveTo(x0, y(v)) : ctx.lineTo(x0 + i * dx, y(v))));
  ctx.stroke();
}

module.exports = { createSeries, drawSeries };
