'use strict';
// Robot poses as the episode reports them, turned into drawing positions.
// Continuous arenas report the body centre in cm. Grid arenas report the cell (column, row)
// the agent stands on, so the drawing puts it in the middle of that cell.

/** {x, y, heading} in world units for a path entry [x, y, heading] or a frame/pose object. */
function poseToWorld(arena, pose) {
  const [x, y, heading] = Array.isArray(pose) ? pose : [pose.x, pose.y, pose.heading];
  const centre = arena.kind === 'grid' ? 0.5 : 0;
  return { x: x + centre, y: y + centre, heading: heading || 0 };
}

/**
 * The part of the path to draw: all of it, or, while a frame is shown, the poses up to and
 * including that frame's step (path[0] is the start pose, path[n] the pose after step n).
 */
function pathUpTo(path, frame) {
  if (!path) return [];
  if (!frame || !Number.isInteger(frame.step)) return path;
  return path.slice(0, Math.max(1, frame.step + 1));
}

/** Where the robot stands: the frame's pose, else the end of the path, else the first start pose. */
function currentPose(arena, path, frame) {
  if (frame) return poseToWorld(arena, frame);
  if (path && path.length > 0) return poseToWorld(arena, path[path.length - 1]);
  const start = arena.start && arena.start[0];
  return start ? poseToWorld(arena, start) : null;
}

/** "col,row" keys of grid cells the path has stood on: in a grid world moving onto food eats it. */
function visitedCells(arena, path) {
  const cells = new Set();
  if (arena.kind !== 'grid') return cells;
  for (const point of path) cells.add(`${Math.floor(point[0])},${Math.floor(point[1])}`);
  return cells;
}

module.exports = { poseToWorld, pathUpTo, currentPose, visitedCells };
