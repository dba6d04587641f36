'use strict';
// Two behaviours side by side: bigger pictures, their scores, their programs.
const { print, parse } = require('../../../lang');
const { drawBehaviour, formatScore } = require('./gallery');

const SIZE = 240;

function renderCompare(doc, entries, { scoreName, pixelRatio = 1 }) {
  const row = doc.createElement('div');
  row.className = 'ev-compare-row';
  for (const entry of entries) {
    const column = doc.createElement('figure');
    const canvas = doc.createElement('canvas');
    canvas.width = SIZE * pixelRatio;
    canvas.height = SIZE * pixelRatio;
    canvas.style.width = `${SIZE}px`;
    canvas.style.height = `${SIZE}px`;
    drawBehaviour(canvas.getContext('2d'), entry.episodes[0], { size: SIZE * pixelRatio, pixelRatio });
    const caption = doc.createElement('figcaption');
    const score = doc.createElement('strong');
    score.textContent = `${scoreName} ${formatScore(entry.score)}`;
    const program = doc.createElement('pre');
    program.className = 'code';
    program.textContent = print(parse(entry.phenotype, { source: 'behaviour' }));
    caption.append(score, program);
    column.append(canvas, caption);
    row.append(column);
  }
  return row;
}

module.exports = { renderCompare };
