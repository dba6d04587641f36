'use strict';
// drawScene: the whole arena picture onto any Canvas2D context (a browser canvas or
// @napi-rs/canvas). It only calls methods of the context it is given: no DOM, no Node.
// Layers, bottom to top: floor and colour regions, heatmap, walls and grid cells, trail, robot,
// sensors, legend — so the heatmap tints the floor but never hides a wall, and the trail stays on top.
const { DEFAULT_PROFILE } = require('../profile');
const { drawFloor, drawStructure, cellsOf } = require('./arena-layer');
const { drawHeatmap } = require('./heatmap-layer');
const { drawTrail } = require('./trail-layer');
const { drawRobot } = require('./robot-layer');
const { drawSensors } = require('./sensors-layer');
const { drawLegend } = require('./legend');
const { traceRoundedRect } = require('./shapes');
const { arenaExtent, createTransform, fitTransform } = require('./transform');
const { pathUpTo, currentPose, visitedCells } = require('./poses');

const DEFAULT_SHOW = Object.freeze({ trail: true, heatmap: true, legend: false, robot: true, sensors: true, grid: false });

function sceneTransform(ctx, { arena, scale, offset, pixelRatio }) {
  if (scale !== undefined) return createTransform({ scale, offsetX: offset?.x ?? 0, offsetY: offset?.y ?? 0, pixelRatio });
  if (!ctx.canvas) throw new Error('drawScene: give a scale (px per unit) when the context has no canvas to fit');
  return fitTransform(arena, ctx.canvas.width, ctx.canvas.height, { pixelRatio });
}

function clipToArena(ctx, arena, transform) {
  const extent = arenaExtent(arena);
  const corner = transform.worldToCanvas(0, 0);
  ctx.beginPath();
  ctx.rect(corner.x, corner.y, transform.toCanvasLength(extent.width), transform.toCanvasLength(extent.height));
  ctx.clip();
}

/** The goal's bounding box in canvas px (a shape, or the grid's `G` cells), or null. */
function goalBox(arena, transform) {
  let points = cellsOf(arena, 'G').flatMap(([col, row]) => [[col, row], [col + 1, row + 1]]);
  if (arena.goal?.shape === 'rect') points = [[arena.goal.x, arena.goal.y], [arena.goal.x + arena.goal.w, arena.goal.y + arena.goal.h]];
  else if (arena.goal?.shape === 'polygon') points = arena.goal.points;
  if (points.length === 0) return null;
  const canvas = points.map(([x, y]) => transform.worldToCanvas(x, y));
  const xs = canvas.map((p) => p.x);
  const ys = canvas.map((p) => p.y);
  return { x0: Math.min(...xs), y0: Math.min(...ys), x1: Math.max(...xs), y1: Math.max(...ys) };
}

/** The card's place: the bottom right, unless the goal is there; then another corner. */
function legendCardBox(arena, transform, width, height) {
  const extent = arenaExtent(arena);
  const inset = transform.px(14); // clear of the boundary wall
  const topLeft = transform.worldToCanvas(0, 0);
  const bottomRight = transform.worldToCanvas(extent.width, extent.height);
  const goal = goalBox(arena, transform);
  const candidates = [
    { x: bottomRight.x - width - inset, y: bottomRight.y - height - inset },
    { x: topLeft.x + inset, y: bottomRight.y - height - inset },
    { x: bottomRight.x - width - inset, y: topLeft.y + inset },
    { x: topLeft.x + inset, y: topLeft.y + inset },
  ];
  const clear = (c) => !goal || c.x > goal.x1 || c.x + width < goal.x0 || c.y > goal.y1 || c.y + height < goal.y0;
  const place = candidates.find(clear) || candidates[0];
  return { ...place, width, height };
}

/** A legend on a white card in a corner of the arena, for views without a margin of their own. */
function drawLegendCard(ctx, arena, transform, maxCount, heatmapScale) {
  const px = transform.px;
  const width = Math.min(transform.toCanvasLength(arenaExtent(arena).width) - px(16), px(420));
  const box = legendCardBox(arena, transform, width, px(58));
  ctx.save();
  traceRoundedRect(ctx, box.x - px(6), box.y - px(4), box.width + px(12), box.height + px(8), px(6));
  ctx.fillStyle = 'rgba(255, 255, 255, 0.88)';
  ctx.fill();
  ctx.restore();
  drawLegend(ctx, box, { maxCount, scale: heatmapScale });
}

/**
 * Draws the arena with an episode's result (trail `result.path`, heatmap `result.visits`) and,
 * while replaying, one `frame` of `result.frames` (robot pose and sensor readings).
 * `scale` is px per world unit (cm, or cells in a grid world); without it the scene fits ctx.canvas.
 * `pixelRatio` is the screen's devicePixelRatio when the canvas is sized in device pixels.
 * Returns the transform, so the caller can map clicks back into the arena, and the heatmap's top count.
 */
function drawScene(ctx, { arena, result, frame, profile = DEFAULT_PROFILE, show = {}, scale, offset, pixelRatio = 1, heatmapScale = 'log' }) {
  const layers = { ...DEFAULT_SHOW, ...show };
  const transform = sceneTransform(ctx, { arena, scale, offset, pixelRatio });
  const path = pathUpTo(result?.path, frame);
  const trail = frame ? [...path, [frame.x, frame.y, frame.heading]] : path;
  let maxCount = 0;
  ctx.save();
  clipToArena(ctx, arena, transform);
  drawFloor(ctx, arena, transform);
  if (layers.heatmap && result?.visits) maxCount = drawHeatmap(ctx, arena, result.visits, transform, { scale: heatmapScale });
  drawStructure(ctx, arena, transform, { grid: layers.grid, eatenCells: visitedCells(arena, trail) });
  if (layers.trail) drawTrail(ctx, arena, trail, transform);
  const pose = currentPose(arena, path, frame);
  if (layers.robot && pose) drawRobot(ctx, arena, profile, pose, transform);
  if (layers.sensors && frame && pose) drawSensors(ctx, arena, profile, pose, frame, transform);
  ctx.restore();
  if (layers.legend && layers.heatmap && result?.visits) drawLegendCard(ctx, arena, transform, maxCount, heatmapScale);
  return { transform, maxCount };
}

module.exports = { DEFAULT_SHOW, drawScene };
