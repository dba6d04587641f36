'use strict';
// The robot seen from above, in the robot's own frame (x forward, y to its right after the
// canvas rotation). Large enough on screen it looks like the NXT explorer: two wheels, the grey
// body, the brick with its screen and orange button, the ultrasonic "eyes" at the front.
// Small (grid worlds, thumbnails) it is a disc with a heading wedge.
const { traceRoundedRect } = require('./shapes');

const DETAIL_MIN_RADIUS_PX = 10;

/** The body radius in world units: the profile's in cm; 0.4 of a cell in a grid world. */
function robotRadius(arena, profile) {
  return arena.kind === 'grid' ? 0.4 : profile.bodyRadiusCm;
}

function drawHeadingWedge(ctx, r, colour) {
  ctx.beginPath();
  ctx.moveTo(r * 0.95, 0);
  ctx.lineTo(-r * 0.35, -r * 0.55);
  ctx.lineTo(-r * 0.1, 0);
  ctx.lineTo(-r * 0.35, r * 0.55);
  ctx.closePath();
  ctx.fillStyle = colour;
  ctx.fill();
}

function drawSimpleRobot(ctx, r) {
  ctx.beginPath();
  ctx.arc(0, 0, r, 0, 2 * Math.PI);
  ctx.fillStyle = '#f28c28';
  ctx.fill();
  ctx.lineWidth = Math.max(1, r * 0.15);
  ctx.strokeStyle = '#3a2a1a';
  ctx.stroke();
  drawHeadingWedge(ctx, r, '#3a2a1a');
}

function drawNxtRobot(ctx, r) {
  const outline = Math.max(1, r * 0.06);
  ctx.strokeStyle = '#2b2b2b';
  ctx.lineWidth = outline;
  for (const side of [-1, 1]) {
    traceRoundedRect(ctx, -r * 0.45, side * r * 0.92 - r * 0.16, r * 0.9, r * 0.32, r * 0.1);
    ctx.fillStyle = '#333333';
    ctx.fill();
  }
  ctx.beginPath();
  ctx.arc(0, 0, r * 0.85, 0, 2 * Math.PI);
  ctx.fillStyle = '#c9ccd1';
  ctx.fill();
  ctx.stroke();
  traceRoundedRect(ctx, -r * 0.55, -r * 0.42, r * 0.9, r * 0.84, r * 0.14);
  ctx.fillStyle = '#f4f4f2';
  ctx.fill();
  ctx.stroke();
  ctx.fillStyle = '#8fa08a';
  ctx.fillRect(-r * 0.08, -r * 0.22, r * 0.32, r * 0.44);
  ctx.beginPath();
  ctx.arc(-r * 0.3, 0, r * 0.11, 0, 2 * Math.PI);
  ctx.fillStyle = '#f28c28';
  ctx.fill();
  traceRoundedRect(ctx, r * 0.55, -r * 0.5, r * 0.25, r, r * 0.08);
  ctx.fillStyle = '#2b2b2b';
  ctx.fill();
  for (const side of [-1, 1]) {
    ctx.beginPath();
    ctx.arc(r * 0.72, side * r * 0.26, r * 0.15, 0, 2 * Math.PI);
    ctx.fillStyle = '#e9e9e9';
    ctx.fill();
  }
  ctx.beginPath();
  ctx.moveTo(r * 1.25, 0);
  ctx.lineTo(r * 0.95, -r * 0.2);
  ctx.lineTo(r * 0.95, r * 0.2);
  ctx.closePath();
  ctx.fillStyle = '#f28c28';
  ctx.fill();
  ctx.stroke();
}

/** Draws the robot at a world pose {x, y, heading}. */
function drawRobot(ctx, arena, profile, pose, transform) {
  const at = transform.worldToCanvas(pose.x, pose.y);
  const r = transform.toCanvasLength(robotRadius(arena, profile));
  ctx.save();
  ctx.translate(at.x, at.y);
  ctx.rotate((-pose.heading * Math.PI) / 180); // heading is anticlockwise, canvas angles clockwise
  ctx.lineJoin = 'round';
  if (r >= transform.px(DETAIL_MIN_RADIUS_PX)) drawNxtRobot(ctx, r);
  else drawSimpleRobot(ctx, Math.max(transform.px(3), r));
  ctx.restore();
}

module.exports = { drawRobot, robotRadius };
