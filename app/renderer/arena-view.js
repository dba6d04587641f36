'use strict';
// The arena canvas: sized to its stage, crisp on high-density screens, redrawn from the
// replay's current frame through the shared drawScene (the same picture `evobot run --png` makes).
const { drawScene } = require('../../sim/draw');

const MAX_CSS_WIDTH = 720;

function extentOf(arena) {
  return { width: arena.width, height: arena.height };
}

/**
 * The visit counts of the first `step` steps, so the heatmap grows with the replay. It counts
 * the cells of path[1..step] (the pose after each step) as the simulator marks its visits.
 */
function visitsUpTo(arena, result, step) {
  const { width, height } = result.visits;
  const counts = new Array(width * height).fill(0);
  const cell = arena.kind === 'grid' ? 1 : arena.cellSize;
  const last = Math.min(step, result.path.length - 1);
  for (let i = 1; i <= last; i++) {
    const [x, y] = result.path[i];
    const col = Math.min(width - 1, Math.max(0, Math.floor(x / cell)));
    const row = Math.min(height - 1, Math.max(0, Math.floor(y / cell)));
    counts[row * width + col] += 1;
  }
  return { width, height, counts };
}

/**
 * @param {{canvas, stage, devicePixelRatio?: number, maxHeight?: () => number}} options
 *   maxHeight: the tallest the picture may be (css px), so tall arenas leave the controls visible
 */
function createArenaView({ canvas, stage, devicePixelRatio = 1, maxHeight = () => Infinity }) {
  const ctx = canvas.getContext('2d');
  let scene = null;

  function fit() {
    if (!scene) return;
    const { width, height } = extentOf(scene.arena);
    const available = Math.min(MAX_CSS_WIDTH, stage.clientWidth - 8 || MAX_CSS_WIDTH, maxHeight() * (width / height));
    const cssWidth = Math.max(160, Math.floor(available));
    const cssHeight = Math.round(cssWidth * (height / width));
    canvas.style.width = `${cssWidth}px`;
    canvas.style.height = `${cssHeight}px`;
    canvas.width = Math.round(cssWidth * devicePixelRatio);
    canvas.height = Math.round(cssHeight * devicePixelRatio);
  }

  function draw() {
    if (!scene) return;
    const { arena, profile, show, replay } = scene;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    let result = null;
    let frame = null;
    if (replay && replay.episode && replay.index >= 0) {
      const full = replay.episode.result;
      frame = replay.episode.frames[replay.index];
      result = replay.finished ? full : { ...full, visits: visitsUpTo(arena, full, frame.step) };
    }
    drawScene(ctx, { arena, profile, result, frame, pixelRatio: devicePixelRatio, show: { ...show, robot: true } });
  }

  return {
    /** @param {{arena, profile, show, replay}} next  replay: {episode, index, finished} */
    show(next) {
      const resized = !scene || scene.arena !== next.arena;
      scene = next;
      if (resized) fit();
      draw();
    },
    refit() {
      fit();
      draw();
    },
    toBlob: () => new Promise((resolve) => canvas.toBlob(resolve, 'image/png')),
  };
}

module.exports = { createArenaView, visitsUpTo };
