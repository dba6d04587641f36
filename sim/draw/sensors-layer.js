'use strict';
// What the robot senses in one frame: the ultrasonic ray to the point it hit (with the distance),
// the colour sensor's spot filled with the colour it read, and a flash when the bumper touches.
const { cssColour } = require('./palette');
const { haloText } = require('./shapes');
const { headingVector } = require('./transform');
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

function drawUltrasonic(ctx, arena, profile, origin, distanceCm, transform) {
  const hit = Number.isFinite(distanceCm) && distanceCm < profile.ultrasonicMaxCm;
  const length = hit ? Math.max(0, distanceCm) : profile.ultrasonicMaxCm;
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

/**
 * Draws a frame's sensor readings around the robot at `pose`. Grid worlds have no ultrasonic or
 * colour sensor (only `food-ahead?`), so only the bumper shows there.
 */
function drawSensors(ctx, arena, profile, pose, frame, transform) {
  if (frame.bump) drawBumpFlash(ctx, arena, profile, pose, transform);
  if (arena.kind === 'grid') return;
  const origin = sensorOrigin(pose, profile);
  if (frame.distanceCm !== undefined) drawUltrasonic(ctx, arena, profile, origin, frame.distanceCm, transform);
  if (frame.colour) drawColourSpot(ctx, origin, frame.colour, transform);
}

module.exports = { drawSensors };
