'use strict';
// How a behaviour's score is said at each toolbox level. Expert: the thesis's name and number
// ("fitness 1167", "codelength 21337.4"), so teachers and researchers see what evolution ranked
// by. Beginner: what a child can watch happen ("reached the goal in 167 steps", "ate 11 of 89",
// "how surprising"), never the words fitness or codelength.
const { getArena } = require('../../sim/arenas');

const EXPERT_NAME = { maze: 'evScoreMaze', codelength: 'evScoreCodelength', food: 'evScoreFood' };
const BEGINNER_NAME = { maze: 'scoreHowWell', codelength: 'scoreSurprising', food: 'scoreFoodEaten' };

/** A score as the counters print it (whole numbers as they are, else one decimal), the decimal
 *  mark the language's ("21644,4" in German); no thousands marks, as the thesis prints them. */
const formatScore = (n, language) => new Intl.NumberFormat(language || 'en', {
  useGrouping: false, minimumFractionDigits: Number.isInteger(n) ? 0 : 1, maximumFractionDigits: Number.isInteger(n) ? 0 : 1,
}).format(n);

/** The food cells of an arena (a name or an arena object): 0 for arenas without food. */
function foodInArena(arena) {
  const { kind, grid } = typeof arena === 'string' ? getArena(arena) : arena;
  if (kind !== 'grid') return 0;
  return grid.reduce((n, row) => n + [...row].filter((ch) => ch === 'F').length, 0);
}

/** What a fitness kind is called at a level (a chart's or histogram's label). */
function scoreName(fitness, level, t) {
  return t((level === 'expert' ? EXPERT_NAME : BEGINNER_NAME)[fitness]);
}

/**
 * One behaviour's score in words. `result` is the episode the child would see (the first
 * arena's: steps, goalReached, foodEaten); `score` is what evolution ranked by.
 * @param {{fitness: 'maze'|'codelength'|'food', score: number, result: object, arena: string|object}} behaviour
 * @param {'beginner'|'expert'} level  @param {(key, vars?) => string} t  @param {string} [language] the number's
 */
function scoreSentence({ fitness, score, result, arena }, level, t, language = 'en') {
  if (level === 'expert') return `${scoreName(fitness, level, t)} ${formatScore(score, language)}`;
  if (fitness === 'maze') return result.goalReached ? t('scoreGoalIn', { steps: result.steps }) : t('scoreNoGoal');
  if (fitness === 'food') return t('scoreAte', { n: result.foodEaten ?? 0, total: foodInArena(arena) });
  return `${scoreName(fitness, level, t)} ${formatScore(score, language)}`;
}

/**
 * Where a score sits between the lowest and highest of its gallery (0..1), for the "how
 * surprising" bar: codelengths of one arena differ in their last digits, so the bar spreads
 * the gallery's own range. A gallery of equal scores fills every bar.
 */
function shareOfRange(score, scores) {
  const lo = Math.min(...scores);
  const hi = Math.max(...scores);
  return hi > lo ? (score - lo) / (hi - lo) : 1;
}

module.exports = { scoreSentence, scoreName, shareOfRange, foodInArena, formatScore };
