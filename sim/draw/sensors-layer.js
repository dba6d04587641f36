'use strict';
// What the robot senses in one frame: the ultrasonic ray to the point it hit (with the distance),
// the colour sensor's spot filled with the colour it read, and a flash when the bumper touches.
const { cssColour } = require('./palette');
const { haloText } = require('./shapes');
const { headingVector, snappedRect } = require('./transform');
const { robotRadius } = require('./robot-layer');

const RAY_COLOUR = '#1565c0';
const NEAR_COLOUR = '#e65100'; // the ray turns orange once `obstacle-ahead?` would be true

function sensorOrigin(pose, profile) {
  const { dx, dy } = headingVector(pose.heading);
  return { x: pose.x + dx * profile.sensorOffsetCm, y: pose.y + dy * profile.sensorOffsetCm, dx, dy };
}

/** A point moved inside the arena's canvas rectangle, `inset` px from its edges. */
function keepInside(arena, transform, point, inset) {
  const topLeft = transform.worldToCanvas(0, 0);
  const bottomRight = transform.worldToCanvas(arena.width, arena.height);
  return {
    x: Math.min(bottomRight.x - inset, Math.max(topLeft.x + inset, point.x)),
    y: Math.min(bottomRight.y - inset, Math.max(topLeft.y + inset, point.y)),
  };
}

/**
 * The ray from `origin` (world units, with its direction dx, dy); `unitsPerCm` turns the
 * reading into world units (1 in a continuous arena, 1 / cellSize in a grid world).
 */
function drawUltrasonic(ctx, arena, profile, origin, distanceCm, transform, unitsPerCm) {
  const hit = Number.isFinite(distanceCm) && distanceCm < profile.ultrasonicMaxCm;
  const length = (hit ? Math.max(0, distanceCm) : profile.ultrasonicMaxCm) * unitsPerCm;
  const from = transform.worldToCanvas(origin.x, origin.y);
  const to = transform.worldToCanvas(origin.x + origin.dx * length, origin.y + origin.dy * length);
  const near = hit && distanceCm < profile.obstacleThresholdCm;
  const colour = near ? NEAR_COLOUR : RAY_COLOUR;
  ctx.save();
  ctx.lineCap = 'round';
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
  ctx.lineWidth = transform.px(4);
  if (!hit) ctx.setLineDash([transform.px(6), transform.px(6)]);
  ctx.beginPath();
  ctx.moveTo(from.x, from.y);
  ctx.lineTo(to.x, to.y);
  ctx.stroke();
  ctx.strokeStyle = colour;
  ctx.lineWidth = transform.px(2);
  ctx.stroke();
  ctx.setLineDash([]);
  if (hit) {
    ctx.beginPath();
    ctx.arc(to.x, to.y, transform.px(4), 0, 2 * Math.PI);
    ctx.fillStyle = colour;
    ctx.fill();
  }
  const label = hit ? `${Math.round(distanceCm)} cm` : 'nothing';
  const aside = transform.px(12);
  // Beside the ray's middle, off to the robot's left so it does not cover the line, and inside
  // the arena even when the ray runs into the boundary wall.
  const middle = keepInside(arena, transform, {
    x: (from.x + to.x) / 2 + origin.dy * aside,
    y: (from.y + to.y) / 2 - origin.dx * aside,
  }, transform.px(24));
  haloText(ctx, label, middle.x, middle.y, { sizePx: transform.px(13), weight: 'bold', colour, align: 'center', baseline: 'middle' });
  ctx.restore();
}

function drawColourSpot(ctx, origin, colour, transform) {
  const at = transform.worldToCanvas(origin.x, origin.y);
  const radius = Math.max(transform.px(4), transform.toCanvasLength(1.5));
  ctx.save();
  ctx.beginPath();
  ctx.arc(at.x, at.y, radius + transform.px(1.5), 0, 2 * Math.PI);
  ctx.fillStyle = '#ffffff';
  ctx.fill();
  ctx.beginPath();
  ctx.arc(at.x, at.y, radius, 0, 2 * Math.PI);
  ctx.fillStyle = cssColour(colour);
  ctx.fill();
  ctx.lineWidth = transform.px(1.5);
  ctx.strokeStyle = '#1b1b1b';
  ctx.stroke();
  ctx.restore();
}

function drawBumpFlash(ctx, arena, profile, pose, transform) {
  const at = transform.worldToCanvas(pose.x, pose.y);
  const r = transform.toCanvasLength(robotRadius(arena, profile)) * 1.3;
  const facing = (-pose.heading * Math.PI) / 180;
  ctx.save();
  ctx.strokeStyle = '#d50000';
  ctx.lineWidth = transform.px(3);
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.arc(at.x, at.y, r, facing - 0.7, facing + 0.7);
  ctx.stroke();
  ctx.restore();
}

/** The cell `food-ahead?` looks at, outlined (wrapping round in a toroidal world). */
function drawCellAhead(ctx, arena, pose, transform) {
  const { dx, dy } = headingVector(pose.heading);
  let col = Math.floor(pose.x + Math.round(dx));
  let row = Math.floor(pose.y + Math.round(dy));
  if (arena.wrap) {
    col = (col + arena.width) % arena.width;
    row = (row + arena.height) % arena.height;
  } else if (col < 0 || row < 0 || col >= arena.width || row >= arena.height) {
    return;
  }
  const cell = snappedRect(transform, col, row, 1, 1);
  const width = transform.px(2);
  ctx.save();
  ctx.strokeStyle = RAY_COLOUR;
  ctx.lineWidth = width;
  ctx.setLineDash([transform.px(4), transform.px(3)]);
  ctx.strokeRect(cell.x + width / 2, cell.y + width / 2, cell.width - width, cell.height - width);
  ctx.restore();
}

/**
 * Draws a frame's sensor readings around the robot at `pose`. In a grid world the ray starts at
 * the edge of the robot's cell and counts whole cells; the colour spot is left out there (the
 * reading is of the robot's own cell, under it), and the cell ahead is outlined instead.
 */
function drawSensors(ctx, arena, profile, pose, frame, transform) {
  if (frame.bump) drawBumpFlash(ctx, arena, profile, pose, transform);
  if (arena.kind === 'grid') {
    const { dx, dy } = headingVector(pose.heading);
    drawCellAhead(ctx, arena, pose, transform);
    const edge = { x: pose.x + dx / 2, y: pose.y + dy / 2, dx, dy };
    if (frame.distanceCm !== undefined) drawUltrasonic(ctx, arena, profile, edge, frame.distanceCm, transform, 1 / arena.cellSize);
    return;
  }
  const origin = sensorOrigin(pose, profile);
  if (frame.distanceCm !== undefined) drawUltrasonic(ctx, arena, profile, origin, frame.distanceCm, transform, 1);
  if (frame.colour) drawColourSpot(ctx, origin, frame.colour, transform);
}

module.exports = { drawSensors };
