'use strict';
// The heatmap's legend: a swatch for "not visited", the colour bar with visit counts under it,
// and optionally the episode's counters beside it.
const { heatmapColour, countToUnit } = require('./colour-map');
const { fontOf } = require('./shapes');
const { cellsOf } = require('./arena-layer');

const TEXT = '#1b1b1b';
// The legend's words; the IDE passes them in the UI language.
const ENGLISH_WORDS = Object.freeze({ visitsLog: 'Visits per cell (log scale)', visitsLinear: 'Visits per cell (linear scale)', none: 'none' });

/** The smallest of 1, 2, 5, 10, 20, 50 … that cuts `span` into at most `parts` parts. */
function niceStep(span, parts) {
  for (let decade = 1; ; decade *= 10) {
    for (const step of [1, 2, 5]) if (span / (step * decade) <= parts) return step * decade;
  }
}

/** Candidate tick values below `maxCount`: 2, 5, 10, 20, 50 … (log) or multiples of a round step (linear). */
function tickCandidates(maxCount, scale, maxTicks) {
  const values = [];
  if (scale === 'linear') {
    const step = niceStep(maxCount, maxTicks);
    for (let value = step; value < maxCount; value += step) values.push(value);
  } else {
    for (let decade = 1; decade < maxCount; decade *= 10) {
      for (const value of [decade, 2 * decade, 5 * decade]) if (value > 1 && value < maxCount) values.push(value);
    }
  }
  return values;
}

/**
 * Tick values for the bar: 1 (the fewest visits a painted cell has), round values between, and
 * the maximum, thinned so that neighbours stay at least 1/maxTicks of the bar apart.
 */
function legendTicks(maxCount, scale, maxTicks) {
  if (!(maxCount > 0)) return [];
  const spacing = 1 / maxTicks;
  const at = (value) => countToUnit(value, maxCount, scale);
  const ticks = [1];
  for (const value of tickCandidates(maxCount, scale, maxTicks)) {
    if (at(value) - at(ticks[ticks.length - 1]) >= spacing * 0.9 && 1 - at(value) >= spacing * 0.8) ticks.push(value);
  }
  if (maxCount > 1) ticks.push(maxCount);
  return ticks;
}

/**
 * Counters worth reading beside the picture, from an episode result: food only where there is
 * food, the goal and the maze fitness (eq. 4.2, which rewards reaching a goal) only where there is a goal.
 */
function resultCounters(result, arena) {
  const counters = [['steps', result.steps], ['moves', result.moves], ['turns', result.turns], ['bumps', result.bumps]];
  const food = cellsOf(arena, 'F').length;
  if (food > 0 && result.foodEaten !== undefined) counters.push(['food eaten', `${result.foodEaten} of ${food}`]);
  if (arena.goal || cellsOf(arena, 'G').length > 0) {
    counters.push(['goal reached', result.goalReached ? 'yes' : 'no']);
    if (Number.isFinite(result.fitness?.maze)) counters.push(['maze fitness', result.fitness.maze]);
  }
  return counters.filter(([, value]) => value !== undefined && value !== null);
}

function drawColourBar(ctx, x, y, width, height) {
  const gradient = ctx.createLinearGradient(x, 0, x + width, 0);
  for (let i = 0; i <= 20; i += 1) {
    const [r, g, b] = heatmapColour(i / 20);
    gradient.addColorStop(i / 20, `rgb(${r}, ${g}, ${b})`);
  }
  ctx.fillStyle = gradient;
  ctx.fillRect(x, y, width, height);
  ctx.strokeStyle = TEXT;
  ctx.lineWidth = 1;
  ctx.strokeRect(x + 0.5, y + 0.5, width - 1, height - 1);
}

/** The "not visited" swatch, the colour bar and its ticks, from box.x over `width` px. */
function drawScaleSection(ctx, box, width, fontPx, { maxCount, scale, words }) {
  const barLeft = box.x + fontPx * 5.5;
  const barWidth = width - (barLeft - box.x) - fontPx;
  const barTop = box.y + fontPx * 1.6;
  const barHeight = fontPx * 1.2;
  ctx.fillStyle = TEXT;
  ctx.font = fontOf(fontPx, 'bold');
  ctx.fillText(scale === 'log' ? words.visitsLog : words.visitsLinear, box.x, box.y + fontPx);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(box.x, barTop, fontPx * 1.6, barHeight);
  ctx.strokeStyle = TEXT;
  ctx.lineWidth = 1;
  ctx.strokeRect(box.x + 0.5, barTop + 0.5, fontPx * 1.6 - 1, barHeight - 1);
  ctx.fillStyle = TEXT;
  ctx.font = fontOf(fontPx * 0.9);
  ctx.fillText(words.none, box.x + fontPx * 1.9, barTop + barHeight * 0.8);
  drawColourBar(ctx, barLeft, barTop, barWidth, barHeight);
  ctx.fillStyle = TEXT;
  ctx.textAlign = 'center';
  for (const value of legendTicks(maxCount, scale, Math.max(2, Math.floor(barWidth / (fontPx * 3.5))))) {
    const tickX = barLeft + countToUnit(value, maxCount, scale) * barWidth;
    ctx.fillRect(Math.round(tickX) - 0.5, barTop + barHeight, 1, fontPx * 0.4);
    ctx.fillText(String(value), Math.min(tickX, barLeft + barWidth - fontPx), barTop + barHeight + fontPx * 1.4);
  }
  ctx.textAlign = 'left';
}

/** Counters in two columns; the font shrinks until the longest "label: value" fits its column. */
function drawCounters(ctx, counters, left, top, width, fontPx) {
  const columnWidth = width / 2;
  let sizePx = fontPx * 0.9;
  ctx.font = fontOf(sizePx, 'bold');
  const widest = Math.max(...counters.map(([label, value]) => ctx.measureText(`${label}: ${value}`).width));
  if (widest > columnWidth - 10) sizePx *= (columnWidth - 10) / widest;
  ctx.fillStyle = TEXT;
  counters.forEach(([label, value], i) => {
    const x = left + (i % 2) * columnWidth;
    const y = top + fontPx * (1 + Math.floor(i / 2) * 1.35);
    ctx.font = fontOf(sizePx);
    ctx.fillText(`${label}:`, x, y);
    const valueX = x + ctx.measureText(`${label}: `).width;
    ctx.font = fontOf(sizePx, 'bold');
    ctx.fillText(String(value), valueX, y);
  });
}

/**
 * Draws the legend into box {x, y, width, height} (canvas px): the colour scale when there are
 * visits (`maxCount` > 0 labels its top; `emptyScale` draws it unlabelled before any run) and the
 * `counters`, a list of [label, value], on the right. `words` are its texts (English by default).
 */
function drawLegend(ctx, box, { maxCount, scale = 'log', counters = [], words = ENGLISH_WORDS, emptyScale = false }) {
  const fontPx = Math.max(10, box.height / 4.2); // the box's height sets the text size
  const countersWidth = counters.length > 0 ? Math.min(box.width * 0.45, fontPx * 24) : 0;
  ctx.save();
  ctx.textBaseline = 'alphabetic';
  if (maxCount > 0 || emptyScale) drawScaleSection(ctx, box, box.width - countersWidth, fontPx, { maxCount, scale, words: { ...ENGLISH_WORDS, ...words } });
  // Without a colour scale the counters move to the left edge, where the eye starts reading.
  const countersLeft = maxCount > 0 ? box.x + box.width - countersWidth : box.x;
  if (counters.length > 0) drawCounters(ctx, counters, countersLeft, box.y, countersWidth, fontPx);
  ctx.restore();
}

module.exports = { drawLegend, legendTicks, resultCounters };
