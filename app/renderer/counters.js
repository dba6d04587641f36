'use strict';
// The counters under the arena. While a replay runs they count the frames shown so far;
// once it has finished they show the episode result itself, the numbers `evobot run` prints.

const MOVE_ACTIONS = new Set(['forward', 'backward', 'forward-until-bump']);
const TURN_ACTIONS = new Set(['left', 'right', 'turn-around']);

/** Counts over frames[0..index]. */
function tallyFrames(frames, index) {
  const tally = { steps: 0, moves: 0, turns: 0, bumps: 0, goalReached: false };
  for (let i = 0; i <= index && i < frames.length; i++) {
    const frame = frames[i];
    tally.steps = frame.step;
    if (MOVE_ACTIONS.has(frame.action)) tally.moves += 1;
    if (TURN_ACTIONS.has(frame.action)) tally.turns += 1;
    if (frame.bump) tally.bumps += 1;
    tally.goalReached = tally.goalReached || Boolean(frame.goalReached);
  }
  return tally;
}

const hasFood = (arena) => arena.kind === 'grid' && arena.grid.some((row) => row.includes('F'));
const formatNumber = (n) => (Number.isInteger(n) ? String(n) : n.toFixed(1));

/**
 * @param {object} arena
 * @param {{episode: {frames, result}|null, index: number, finished: boolean}} replay
 * @param {(key: string) => string} t
 * @returns {{key: string, label: string, value: string, good?: boolean}[]}
 */
function counterRows(arena, { episode, index, finished }, t) {
  const rows = [];
  const add = (key, value, good) => rows.push({ key, label: t(key), value, good });
  if (!episode) {
    for (const key of ['cSteps', 'cMoves', 'cTurns', 'cObstacles', 'cBumps', 'cGoal', 'cFitness', 'cCodelength']) add(key, '–');
    return rows;
  }
  const { result } = episode;
  const live = finished ? null : tallyFrames(episode.frames, index);
  const pick = (field) => String(live ? live[field] : result[field]);
  add('cSteps', pick('steps'));
  add('cMoves', pick('moves'));
  add('cTurns', pick('turns'));
  add('cObstacles', finished ? String(result.obstaclesDetected) : '…');
  add('cBumps', pick('bumps'));
  const goal = live ? live.goalReached : result.goalReached;
  add('cGoal', goal ? t('yes') : t('no'), goal);
  if (hasFood(arena)) add('cFood', finished ? String(result.foodEaten) : '…');
  add('cFitness', finished ? formatNumber(result.fitness.maze) : '…');
  add('cCodelength', finished ? formatNumber(result.fitness.codelength) : '…');
  return rows;
}

/** Writes the rows into a <dl>, reusing its children so screen readers are not flooded. */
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
    item.dataset.counter = row.key;
    item.classList.toggle('yes', row.good === true);
    item.children[0].textContent = row.label;
    item.children[1].textContent = row.value;
  });
}

module.exports = { counterRows, renderCounters, tallyFrames };
