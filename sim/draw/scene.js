'use strict';
// drawScene: the whole arena picture onto any Canvas2D context (a browser canvas or
// @napi-rs/canvas). It only calls methods of the context it is given: no DOM, no Node.
// Layers, bottom to top: floor and colour regions, heatmap, walls and grid cells, trail, robot,
// sensors — so the heatmap tints the floor but never hides a wall, and the trail stays on top.
// The legend is never drawn over the arena (it would hide a start or a goal): callers put
// drawLegend in a strip of its own beside the picture (the IDE's view, `evobot run --png`).
const { DEFAULT_PROFILE } = require('../profile');
const { drawFloor, drawStructure } = require('./arena-layer');
const { drawHeatmap } = require('./heatmap-layer');
const { drawTrail } = require('./trail-layer');
const { drawRobot } = require('./robot-layer');
const { drawSensors } = require('./sensors-layer');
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

/**
 * Draws the arena with an episode's result (trail `result.path`, heatmap `result.visits`) and,
 * while replaying, one `frame` of `result.frames` (robot pose and sensor readings).
 * `scale` is px per world unit (cm, or cells in a grid world); without it the scene fits ctx.canvas.
 * `pixelRatio` is the screen's devicePixelRatio when the canvas is sized in device pixels.
 * `cache` (createLayerCache) keeps the floor and the structure between frames of one replay.
 * Returns the transform, so the caller can map clicks back into the arena, and the heatmap's top count.
 */
function drawScene(ctx, { arena, result, frame, profile = DEFAULT_PROFILE, show = {}, scale, offset, pixelRatio = 1, heatmapScale = 'log', cache = null }) {
  const layers = { ...DEFAULT_SHOW, ...show };
  const transform = sceneTransform(ctx, { arena, scale, offset, pixelRatio });
  const path = pathUpTo(result?.path, frame);
  const trail = frame ? [...path, [frame.x, frame.y, frame.heading]] : path;
  const eatenCells = visitedCells(arena, trail);
  // With a cache (layer-cache.js) the floor and the structure are painted once per arena and size.
  const still = (name, key, paint) => (cache ? cache.draw(ctx, name, [arena, transform.scale, transform.offsetX, transform.offsetY, pixelRatio, ...key], paint) : paint(ctx));
  let maxCount = 0;
  ctx.save();
  clipToArena(ctx, arena, transform);
  still('floor', [], (layer) => drawFloor(layer, arena, transform));
  if (layers.heatmap && result?.visits) maxCount = drawHeatmap(ctx, arena, result.visits, transform, { scale: heatmapScale });
  // Food eaten changes a grid world's structure: the cells walked over are part of its key.
  still('structure', [layers.grid, [...eatenCells].join(' ')], (layer) => drawStructure(layer, arena, transform, { grid: layers.grid, eatenCells }));
  if (layers.trail) drawTrail(ctx, arena, trail, transform);
  const pose = currentPose(arena, path, frame);
  if (layers.robot && pose) drawRobot(ctx, arena, profile, pose, transform);
  if (layers.sensors && frame && pose) drawSensors(ctx, arena, profile, pose, frame, transform);
  ctx.restore();
  return { transform, maxCount };
}

module.exports = { DEFAULT_SHOW, drawScene };
