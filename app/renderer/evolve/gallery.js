'use strict';
// The gallery: one card per distinct behaviour (thumbnail with trail and heatmap, its score,
// Watch / Open as blocks / Compare), the most interesting first and the least interesting at
// the other end for contrast (thesis fig. 5.5). It renders, and keeps a gallery in a project
// (programs and scores only: the pictures are replayed); the panel gives the actions.
const { parse } = require('../../../lang');
const { drawScene, fitTransform } = require('../../../sim/draw');
const { getArena } = require('../../../sim/arenas');
const { SAVED_GALLERY_LIMIT, replayRuns } = require('./settings');
const { replayRequest, cardEpisode } = require('./team-replay');
const { scoreSentence, scoreName, shareOfRange, formatScore } = require('../score-words');

const THUMB = 132;

/** Draws a behaviour's first episode (trail and heatmap) into a size×size square of ctx. */
function drawBehaviour(ctx, episode, { size, x = 0, y = 0, pixelRatio = 1 }) {
  const arena = getArena(episode.arena);
  const fit = fitTransform(arena, size, size, { x, y, margin: 2 });
  drawScene(ctx, {
    arena, result: episode, pixelRatio, scale: fit.scale, offset: { x: fit.offsetX, y: fit.offsetY },
    show: { trail: true, heatmap: true, legend: false, robot: false, sensors: false, grid: false },
  });
}

function button(doc, text, className, onClick) {
  const b = doc.createElement('button');
  b.type = 'button';
  b.className = className;
  b.textContent = text;
  b.addEventListener('click', onClick);
  return b;
}

/**
 * A card's score line: its place, then at the expert level the score's name and number, at the
 * beginner level the sentence a child can check (score-words.js), with a bar for "how surprising".
 */
function scoreLine(doc, entry, i, { t, level, fitness, scores }) {
  const line = doc.createElement('div');
  line.className = 'ev-score';
  const add = (tag, className, text) => line.appendChild(Object.assign(doc.createElement(tag), { className, textContent: text }));
  add('span', 'ev-place', `#${i + 1}`);
  line.append(' ');
  if (level === 'expert') {
    add('span', 'small', scoreName(fitness, level, t));
    line.append(' ');
    add('strong', 'ev-score-value', formatScore(entry.score, doc.documentElement.lang));
  } else if (fitness === 'codelength') {
    add('span', 'ev-score-text', scoreName(fitness, level, t));
    const bar = add('meter', 'ev-score-bar', '');
    Object.assign(bar, { min: 0, max: 1, value: shareOfRange(entry.score, scores) });
    bar.setAttribute('aria-label', scoreName(fitness, level, t));
  } else {
    add('span', 'ev-score-text', scoreSentence({ fitness, score: entry.score, result: entry.episodes[0], arena: entry.episodes[0].arena }, level, t, doc.documentElement.lang));
  }
  if (entry.episodes.some((e) => e.goalReached)) add('span', 'ev-goal', '★');
  return line;
}

/**
 * @param {HTMLElement} list where the cards go (emptied first)
 * @param {Object[]} entries gallery entries from the evolution worker
 * @param {{t, level: string, fitness: string, scores: number[], programText: (entry) => string, pixelRatio?: number,
 *   onWatch, onOpen, onCompare, least?: boolean}} options  scores: every score the gallery shows (the bars' range);
 *   programText: the entry's program as the picture's name
 */
function renderCards(list, entries, { t, level, fitness, scores, programText, pixelRatio = 1, onWatch, onOpen, onCompare, least = false }) {
  const doc = list.ownerDocument;
  list.replaceChildren();
  entries.forEach((entry, i) => {
    const card = doc.createElement('li');
    card.className = `ev-card${least ? ' least' : ''}`;
    card.dataset.rank = String(i);
    const canvas = doc.createElement('canvas');
    canvas.width = THUMB * pixelRatio;
    canvas.height = THUMB * pixelRatio;
    canvas.style.width = `${THUMB}px`;
    canvas.style.height = `${THUMB}px`;
    canvas.setAttribute('role', 'img');
    canvas.setAttribute('aria-label', programText(entry));
    drawBehaviour(canvas.getContext('2d'), entry.episodes[0], { size: THUMB * pixelRatio, pixelRatio });
    canvas.addEventListener('click', () => onWatch(entry));
    const score = scoreLine(doc, entry, i, { t, level, fitness, scores });
    const actions = doc.createElement('div');
    actions.className = 'ev-card-actions';
    actions.append(
      button(doc, t('evWatch'), 'ev-watch', () => onWatch(entry)),
      button(doc, t('evOpen'), 'ev-open go', () => onOpen(entry)),
      button(doc, t('evCompare'), 'ev-compare-btn', () => onCompare(entry)),
    );
    card.append(canvas, score, actions);
    list.append(card);
  });
}

/** What a project keeps of a finished search's gallery (checked by settings.savedGalleryProblem). */
function savedGallery(job, gallery) {
  const keep = (entries) => entries.slice(0, SAVED_GALLERY_LIMIT).map(({ phenotype, score, found, start }) => ({ phenotype, score, found: found || null, ...(start === undefined ? {} : { start }) }));
  return {
    kind: job.kind, goal: job.goal, grammarLabel: job.grammarLabel, seed: job.settings.seed || 0,
    replay: { ...job.replay }, top: keep(gallery.top), bottom: keep(gallery.bottom),
  };
}

/**
 * A saved gallery as the panel shows one: each card replayed in the simulator worker with the
 * arenas, start poses, steps and seed its score came from (the simulation is deterministic, so the pictures
 * are the ones the class saw). The score shown is the saved one.
 * @param {Object} saved a checked saved gallery
 * @param {{run: function(Object): Promise<{result}>}} sim
 * @returns {Promise<{job, gallery: {top, bottom}}>}
 */
async function replaySavedGallery(saved, sim) {
  const { replay } = saved;
  const replayCard = async (card, rank) => {
    const program = parse(card.phenotype, { source: 'gallery' });
    const episodes = await Promise.all(replayRuns(replay, card.start).map(async ({ arena, seed }) => {
      return cardEpisode(await sim.run(replayRequest(program, arena, { ...replay, seed })), arena);
    }));
    return { rank, phenotype: card.phenotype, score: card.score, found: card.found, ...(card.start === undefined ? {} : { start: card.start }), episodes };
  };
  const [top, bottom] = await Promise.all([saved.top, saved.bottom].map((cards) => Promise.all(cards.map(replayCard))));
  const job = { kind: saved.kind, goal: saved.goal, grammarLabel: saved.grammarLabel, replay, settings: { seed: saved.seed } };
  return { job, gallery: { top, bottom } };
}

module.exports = { renderCards, drawBehaviour, savedGallery, replaySavedGallery, THUMB };
