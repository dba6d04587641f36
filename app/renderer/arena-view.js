'use strict';
// The arena canvas: sized to its stage, crisp on high-density screens, redrawn from the
// replay's current frame through the shared drawScene (the same picture `evobot run --png` makes).
const { drawScene, drawLegend } = require('../../sim/draw');
const { createLayerCache } = require('../../sim/draw/layer-cache');
const { visitsUpTo } = require('./replay-visits');
const { drawTeam } = require('./robots/team-picture');

const MAX_CSS_WIDTH = 720;
const LEGEND_CSS_HEIGHT = 50;

function extentOf(arena) {
  return { width: arena.width, height: arena.height };
}

/**
 * @param {{canvas, stage, devicePixelRatio?: number, maxHeight?: () => number,
 *          legend?: {canvas: HTMLCanvasElement, words: () => Object}}} options
 *   maxHeight: the tallest the picture may be (css px), so tall arenas leave the controls visible
 *   legend: a canvas under the picture for the heatmap's legend (never over the arena, where it
 *     would hide a start or a goal), with its words in the UI language
 */
function createArenaView({ canvas, stage, devicePixelRatio = 1, maxHeight = () => Infinity, legend = null }) {
  const ctx = canvas.getContext('2d');
  // The floor and the walls are painted once per arena and size, not at every replay frame.
  const layers = createLayerCache((width, height) => Object.assign(canvas.ownerDocument.createElement('canvas'), { width, height }));
  let scene = null;
  let shownLegend = false;

  const legendShown = () => Boolean(legend && scene && scene.show.legend && scene.show.heatmap);

  function fit() {
    if (!scene) return;
    shownLegend = legendShown();
    const legendHeight = shownLegend ? LEGEND_CSS_HEIGHT : 0;
    const { width, height } = extentOf(scene.arena);
    const available = Math.min(MAX_CSS_WIDTH, stage.clientWidth - 8 || MAX_CSS_WIDTH, (maxHeight() - legendHeight) * (width / height));
    const cssWidth = Math.max(160, Math.floor(available));
    const cssHeight = Math.round(cssWidth * (height / width));
    canvas.style.width = `${cssWidth}px`;
    canvas.style.height = `${cssHeight}px`;
    canvas.width = Math.round(cssWidth * devicePixelRatio);
    canvas.height = Math.round(cssHeight * devicePixelRatio);
    if (!legend) return;
    legend.canvas.hidden = !shownLegend;
    legend.canvas.style.width = `${cssWidth}px`;
    legend.canvas.style.height = `${LEGEND_CSS_HEIGHT}px`;
    legend.canvas.width = canvas.width; // clears it: drawn again on the next draw()
    legend.canvas.height = Math.round(LEGEND_CSS_HEIGHT * devicePixelRatio);
    legendKey = null;
  }

  // The legend changes only with the top count and the words: replays redraw it when one does.
  let legendKey = null;

  function drawLegendStrip(maxCount) {
    const words = legend.words();
    const key = JSON.stringify([maxCount, words]);
    if (key === legendKey) return;
    legendKey = key;
    const strip = legend.canvas.getContext('2d');
    strip.setTransform(1, 0, 0, 1, 0, 0);
    strip.clearRect(0, 0, legend.canvas.width, legend.canvas.height);
    const inset = 4 * devicePixelRatio;
    const box = { x: inset, y: inset, width: legend.canvas.width - 2 * inset, height: legend.canvas.height - 3 * inset }; // room for the tick labels under the bar
    drawLegend(strip, box, { maxCount, words, emptyScale: true });
  }

  function draw() {
    if (!scene) return;
    const { arena, profile, show, replay } = scene;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (scene.team) {
      // Several robots in the arena (robots/team-picture.js).
      const { maxCount } = drawTeam(ctx, { ...scene, pixelRatio: devicePixelRatio });
      if (shownLegend) drawLegendStrip(maxCount);
      return;
    }
    let result = null;
    let frame = null;
    if (replay && replay.episode && replay.index >= 0) {
      const full = replay.episode.result;
      frame = replay.episode.frames[replay.index];
      result = replay.finished ? full : { ...full, visits: visitsUpTo(arena, full, frame.step) };
    }
    const { maxCount } = drawScene(ctx, { arena, profile, result, frame, pixelRatio: devicePixelRatio, show: { ...show, robot: true }, cache: layers });
    if (shownLegend) drawLegendStrip(maxCount);
  }

  return {
    /**
     * @param {{arena, profile, show, replay, team?}} next  replay: {episode, index, finished};
     *   team: with several robots, {robots: [{name, colour, start}], heatmapOf: 'all' or a robot's index}
     */
    show(next) {
      const resized = !scene || scene.arena !== next.arena || (legend && Boolean(next.show.legend && next.show.heatmap) !== shownLegend);
      scene = next;
      if (resized) fit();
      draw();
    },
    refit() {
      fit();
      draw();
    },
    /** The picture as shown: the arena, and under it the legend when it is shown. */
    toBlob() {
      let picture = canvas;
      if (shownLegend) {
        picture = canvas.ownerDocument.createElement('canvas');
        picture.width = canvas.width;
        picture.height = canvas.height + legend.canvas.height;
        const out = picture.getContext('2d');
        out.fillStyle = '#ffffff';
        out.fillRect(0, 0, picture.width, picture.height);
        out.drawImage(canvas, 0, 0);
        out.drawImage(legend.canvas, 0, canvas.height);
      }
      return new Promise((resolve) => picture.toBlob(resolve, 'image/png'));
    },
  };
}

module.exports = { createArenaView };
