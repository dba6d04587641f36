'use strict';
// The live chart: best and mean fitness per generation (runs one after another), and the
// explore panel's histogram of scores. Plain Canvas2D, redrawn whole on each update.
const { formatScore } = require('../score-words');

const COLOURS = { best: '#5b4fe0', mean: '#ffb020', axis: '#9aa3c0', text: '#5b6684', bar: '#1faa59' };

function frame(ctx, width, height) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, width, height);
  return { left: 40, top: 10, right: width - 10, bottom: height - 22 };
}

function axes(ctx, box, lo, hi, label, language) {
  ctx.strokeStyle = COLOURS.axis;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(box.left, box.top);
  ctx.lineTo(box.left, box.bottom);
  ctx.lineTo(box.right, box.bottom);
  ctx.stroke();
  ctx.fillStyle = COLOURS.text;
  ctx.font = '11px sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(formatTick(hi, language), box.left - 4, box.top + 8);
  ctx.fillText(formatTick(lo, language), box.left - 4, box.bottom);
  ctx.textAlign = 'center';
  ctx.fillText(label, (box.left + box.right) / 2, box.bottom + 16);
}

/** An axis' number, short (21.6k), with the language's decimal mark (21,6k in German). */
const formatTick = (v, language) => (Math.abs(v) >= 1000 ? `${formatScore(Math.round(v / 100) / 10, language)}k` : formatScore(Math.round(v * 10) / 10, language));

/** The y range of the values, widened when they are all equal so the lines stay visible. */
function rangeOf(values) {
  const finite = values.filter(Number.isFinite);
  if (finite.length === 0) return [0, 1];
  const lo = Math.min(...finite);
  const hi = Math.max(...finite);
  return lo === hi ? [lo - 1, hi + 1] : [lo, hi];
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {{best: number|null, mean: number|null}[]} history one entry per generation
 * @param {{width, height, label, language?: string}} size  language: the numbers' decimal mark
 */
function drawFitnessChart(ctx, history, { width, height, label, language }) {
  const box = frame(ctx, width, height);
  const [lo, hi] = rangeOf(history.flatMap((h) => [h.best, h.mean]));
  axes(ctx, box, lo, hi, label, language);
  const x = (i) => box.left + (history.length <= 1 ? 0 : (i / (history.length - 1)) * (box.right - box.left));
  const y = (v) => box.bottom - ((v - lo) / (hi - lo)) * (box.bottom - box.top);
  for (const key of ['mean', 'best']) {
    ctx.strokeStyle = COLOURS[key];
    ctx.fillStyle = COLOURS[key];
    ctx.lineWidth = key === 'best' ? 3 : 2;
    ctx.beginPath();
    let drawing = false;
    history.forEach((h, i) => {
      if (!Number.isFinite(h[key])) { drawing = false; return; }
      if (drawing) ctx.lineTo(x(i), y(h[key]));
      else ctx.moveTo(x(i), y(h[key]));
      drawing = true;
    });
    ctx.stroke();
    if (history.length === 1 && Number.isFinite(history[0][key])) ctx.fillRect(x(0) - 2, y(history[0][key]) - 2, 5, 5);
  }
}

/** Counts of scores in `bins` equal-width bins between their least and greatest. */
function histogram(scores, bins = 20) {
  const [lo, hi] = rangeOf(scores);
  const counts = new Array(bins).fill(0);
  for (const s of scores) counts[Math.min(bins - 1, Math.floor(((s - lo) / (hi - lo)) * bins))] += 1;
  return { lo, hi, counts };
}

function drawHistogram(ctx, scores, { width, height, label, bins = 20, language }) {
  const box = frame(ctx, width, height);
  const { lo, hi, counts } = histogram(scores, bins);
  const most = Math.max(1, ...counts);
  axes(ctx, box, 0, most, label, language);
  ctx.fillStyle = COLOURS.bar;
  const w = (box.right - box.left) / bins;
  counts.forEach((c, i) => {
    const h = (c / most) * (box.bottom - box.top);
    ctx.fillRect(box.left + i * w + 1, box.bottom - h, Math.max(1, w - 2), h);
  });
  ctx.fillStyle = COLOURS.text;
  ctx.textAlign = 'left';
  ctx.fillText(formatTick(lo, language), box.left, box.bottom + 16);
  ctx.textAlign = 'right';
  ctx.fillText(formatTick(hi, language), box.right, box.bottom + 16);
}

module.exports = { drawFitnessChart, drawHistogram, histogram, rangeOf };
