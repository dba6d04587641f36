'use strict';
// Arena drawing onto any Canvas2D context. Shared by the renderer and Node: no DOM, no Node
// built-ins here (the PNG export lives in png-node.js).
const { drawScene, DEFAULT_SHOW } = require('./scene');
const { renderThumbnail } = require('./thumbnail');
const { heatmapColour, countToUnit, CIVIDIS } = require('./colour-map');
const { drawLegend, resultCounters } = require('./legend');
const { arenaExtent, createTransform, fitTransform, headingVector } = require('./transform');
const { colourToRgb, cssColour } = require('./palette');

module.exports = {
  drawScene,
  DEFAULT_SHOW,
  renderThumbnail,
  heatmapColour,
  countToUnit,
  CIVIDIS,
  drawLegend,
  resultCounters,
  arenaExtent,
  createTransform,
  fitTransform,
  headingVector,
  colourToRgb,
  cssColour,
};
