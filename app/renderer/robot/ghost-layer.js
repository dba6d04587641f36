'use strict';
// The robot's "ghost" over the arena view: a canvas laid exactly over the arena canvas, drawn
// with the same fit transform as drawScene, showing the simulated path (dashed) and the path the
// robot's odometry reports (solid), with the robot's current pose as a ring and a heading tick.
const { fitTransform } = require('../../../sim/draw/transform');

// The first robot's ghost is orange; another linked robot's has its own colour, to tell them apart.
const GHOST_COLOURS = [{ line: '#ff7a00', fill: 'rgba(255, 122, 0, 0.25)' }, { line: '#a020d0', fill: 'rgba(160, 32, 208, 0.25)' }];
const SIM_COLOUR = 'rgba(40, 90, 220, 0.85)';

function strokePath(ctx, transform, points, { colour, width, dash = [] }) {
  if (points.length < 2) return;
  ctx.save();
  ctx.strokeStyle = colour;
  ctx.lineWidth = transform.px(width);
  ctx.lineJoin = 'round';
  ctx.setLineDash(dash.map(transform.px));
  ctx.beginPath();
  points.forEach((p, i) => {
    const c = transform.worldToCanvas(p.x, p.y);
    if (i === 0) ctx.moveTo(c.x, c.y);
    else ctx.lineTo(c.x, c.y);
  });
  ctx.stroke();
  ctx.restore();
}

function drawGhostRobot(ctx, transform, pose, radiusCm, colour) {
  const c = transform.worldToCanvas(pose.x, pose.y);
  const r = Math.max(transform.px(5), transform.toCanvasLength(radiusCm));
  const radians = (pose.heading * Math.PI) / 180;
  ctx.save();
  ctx.strokeStyle = colour.line;
  ctx.fillStyle = colour.fill;
  ctx.lineWidth = transform.px(3);
  ctx.beginPath();
  ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(c.x, c.y);
  ctx.lineTo(c.x + Math.cos(radians) * r * 1.4, c.y - Math.sin(radians) * r * 1.4); // y down, heading 90 = up
  ctx.stroke();
  ctx.restore();
}

/**
 * @param {{overlay: HTMLCanvasElement, arenaCanvas: HTMLCanvasElement, pixelRatio?: number, link?: number}} options
 *   link: which linked robot's ghost (1, 2: its colour)
 */
function createGhostLayer({ overlay, arenaCanvas, pixelRatio = 1, link = 1 }) {
  const ctx = overlay.getContext('2d');
  const colour = GHOST_COLOURS[(link - 1) % GHOST_COLOURS.length];

  /** Follows the arena canvas's size and place (the arena view refits it on resize). */
  function align() {
    if (overlay.width !== arenaCanvas.width) overlay.width = arenaCanvas.width;
    if (overlay.height !== arenaCanvas.height) overlay.height = arenaCanvas.height;
    overlay.style.width = arenaCanvas.style.width;
    overlay.style.height = arenaCanvas.style.height;
    overlay.style.left = `${arenaCanvas.offsetLeft}px`;
    overlay.style.top = `${arenaCanvas.offsetTop}px`;
  }

  return {
    /**
     * @param {{arena, simPath?: {x,y}[], robotPath?: {x,y,heading}[], radiusCm?: number}} scene
     *   poses in the arena's cm; nothing is drawn for a grid world (a robot does not drive there)
     */
    draw({ arena, simPath = [], robotPath = [], radiusCm = 6 }) {
      align();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, overlay.width, overlay.height);
      if (!arena || arena.kind === 'grid' || overlay.width === 0 || overlay.height === 0) return;
      const transform = fitTransform(arena, overlay.width, overlay.height, { pixelRatio });
      strokePath(ctx, transform, simPath, { colour: SIM_COLOUR, width: 2, dash: [6, 4] });
      strokePath(ctx, transform, robotPath, { colour: colour.line, width: 3 });
      if (robotPath.length > 0) drawGhostRobot(ctx, transform, robotPath[robotPath.length - 1], radiusCm, colour);
    },
    clear() {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, overlay.width, overlay.height);
    },
  };
}

module.exports = { createGhostLayer };
