'use strict';
// The counters under the arena. While a replay runs they count the frames shown so far, the
// fitness included; once it has finished they show the episode result itself, the numbers
// `evobot run` prints. At the last frame the two agree (the frames carry every counter).
// The beginner level shows no fitness, calls the codelength "How surprising" and the food
// eaten "11 of 89" (score-words.js); the expert level shows the thesis's numbers by name.
const { mazeFitness } = require('../../sim/metrics');
const { setText, setAttribute } = require('./dom-writes');
const { foodInArena, formatScore } = require('./score-words');

const MOVE_ACTIONS = new Set(['forward', 'backward', 'forward-until-bump']);
const TURN_ACTIONS = new Set(['left', 'right', 'turn-around']);

const emptyTally = () => ({ steps: 0, moves: 0, turns: 0, obstaclesDetected: 0, bumps: 0, foodEaten: 0, goalReached: false });

function addFrame(tally, frame) {
  tally.steps = frame.step;
  if (MOVE_ACTIONS.has(frame.action)) tally.moves += 1;
  if (TURN_ACTIONS.has(frame.action)) tally.turns += 1;
  if (frame.obstacle) tally.obstaclesDetected += 1;
  if (frame.bump) tally.bumps += 1;
  if (frame.foodEaten !== undefined) tally.foodEaten = frame.foodEaten; // grid worlds: eaten so far
  tally.goalReached = tally.goalReached || Boolean(frame.goalReached);
}

// The counters are redrawn every display frame while a replay runs: keep how far each episode's
// frames were counted, so a long replay counts each frame once rather than all of them each time.
const counted = new WeakMap(); // frames → {index, tally}

/** The result's counters over frames[0..index] (all zero before the first frame). */
function tallyFrames(frames, index) {
  const last = Math.min(index, frames.length - 1);
  let known = counted.get(frames);
  if (!known || known.index > last) known = { index: -1, tally: emptyTally() };
  const tally = { ...known.tally };
  for (let i = known.index + 1; i <= last; i++) addFrame(tally, frames[i]);
  counted.set(frames, { index: last, tally: { ...tally } });
  return tally;
}

/** The maze fitness of the counters so far, by the function the result's fitness comes from. */
function liveFitness(tally, result) {
  return mazeFitness({ ...tally, maxSteps: result.maxSteps });
}


/**
 * @param {object} arena
 * @param {{episode: {frames, result}|null, index: number, finished: boolean}} replay
 * @param {(key: string, vars?: object) => string} t
 * @param {'beginner'|'expert'} [level]
 * @param {string} [language] the scores' decimal mark
 * @returns {{key: string, label: string, value: string, good?: boolean}[]}
 */
function counterRows(arena, { episode, index, finished }, t, level = 'expert', language = 'en') {
  const rows = [];
  const expert = level === 'expert';
  const food = foodInArena(arena);
  // The row keeps its key (cCodelength) at both levels; only its label follows the level.
  const add = (key, value, good) => rows.push({ key, label: t(key === 'cCodelength' && !expert ? 'cSurprising' : key), value, good });
  if (!episode) {
    const keys = ['cSteps', 'cMoves', 'cTurns', 'cObstacles', 'cBumps', 'cGoal', ...(food ? ['cFood'] : []), ...(expert ? ['cFitness'] : []), 'cCodelength'];
    for (const key of keys) add(key, '–');
    return rows;
  }
  const { result } = episode;
  const counts = finished ? result : tallyFrames(episode.frames, index);
  add('cSteps', String(counts.steps));
  add('cMoves', String(counts.moves));
  add('cTurns', String(counts.turns));
  add('cObstacles', String(counts.obstaclesDetected));
  add('cBumps', String(counts.bumps));
  add('cGoal', counts.goalReached ? t('yes') : t('no'), counts.goalReached);
  if (food) add('cFood', expert ? String(counts.foodEaten) : t('cFoodOf', { n: counts.foodEaten, total: food }));
  if (expert) add('cFitness', formatScore(finished ? result.fitness.maze : liveFitness(counts, result), language));
  // The codelength scores the whole episode's visits: a property of the program, shown from the start.
  add('cCodelength', formatScore(result.fitness.codelength, language));
  return rows;
}

/** Writes the rows into a <dl>, reusing its children and leaving unchanged ones alone, so screen readers are not flooded. */
function renderCounters(dl, rows) {
  const doc = dl.ownerDocument;
  while (dl.children.length > rows.length) dl.lastChild.remove();
  rows.forEach((row, i) => {
    let item = dl.children[i];
    if (!item) {
      item = doc.createElement('div');
      item.append(doc.createElement('dt'), doc.createElement('dd'));
      dl.append(item);
    }
    setAttribute(item, 'data-counter', row.key);
    if (item.classList.contains('yes') !== (row.good === true)) item.classList.toggle('yes', row.good === true);
    setText(item.children[0], row.label);
    setText(item.children[1], row.value);
  });
}

module.exports = { counterRows, renderCounters, tallyFrames };
