'use strict';
const fs = require('fs');
const path = require('path');
const { counterRows, renderCounters, tallyFrames } = require('../../../app/renderer/counters');
const { runEpisode } = require('../../../sim/episode');
const { getArena } = require('../../../sim/arenas');
const { mazeFitness } = require('../../../sim/metrics');
const { parse } = require('../../../lang');

const t = (key) => key;
const value = (rows, key) => rows.find((r) => r.key === key).value;
const example = (name) => parse(fs.readFileSync(path.join(__dirname, '..', '..', '..', 'examples', `${name}.txt`), 'utf8'));

/** A traced episode as the simulator service hands it to the player. */
function episodeOf(program, arenaName, steps) {
  const { frames, ...result } = runEpisode({ program, arena: getArena(arenaName), steps, trace: true });
  return { frames, result };
}

/** The rows as numbers (goal as a boolean) at every index of a replay still running. */
function liveReplay(arena, episode) {
  return episode.frames.map((_, index) => {
    const rows = counterRows(arena, { episode, index, finished: false }, t);
    const numbers = Object.fromEntries(rows.filter((r) => r.key !== 'cGoal').map((r) => [r.key, Number(r.value)]));
    return { ...numbers, cGoal: value(rows, 'cGoal') === 'yes' };
  });
}

/** The same rows at the end of the replay, where they are the result itself. */
function finishedRows(arena, episode) {
  const rows = counterRows(arena, { episode, index: episode.frames.length - 1, finished: true }, t);
  return Object.fromEntries(rows.map((r) => [r.key, r.value]));
}

function expectNonDecreasing(series, key) {
  for (let i = 1; i < series.length; i++) expect(series[i][key]).toBeGreaterThanOrEqual(series[i - 1][key]);
}

// A left-hand wall follower: it reaches the Hampton Court maze's centre in about 1,000 steps,
// seeing walls and turning all the way (a grid maze: whole cells, the same on every machine).
const WALL_FOLLOWER = 'left ifelse obstacle-ahead? [ right ifelse obstacle-ahead? [ right ] [ forward ] ] [ forward ]';

describe('counters during a maze replay', () => {
  const BUDGET = 1200;
  const arena = getArena('hampton-court');
  const episode = episodeOf(parse(WALL_FOLLOWER), 'hampton-court', BUDGET);
  const { result } = episode;
  const live = liveReplay(arena, episode);

  test('the run exercises every counter (so the checks below test something)', () => {
    expect(result.goalReached).toBe(true);
    expect(result.steps).toBeLessThan(BUDGET);
    for (const field of ['moves', 'turns', 'obstaclesDetected']) expect(result[field]).toBeGreaterThan(0);
  });

  test('at the last frame every live counter shows what the finished replay shows', () => {
    const last = counterRows(arena, { episode, index: episode.frames.length - 1, finished: false }, t);
    const done = finishedRows(arena, episode);
    for (const row of last) expect([row.key, row.value]).toEqual([row.key, done[row.key]]);
    expect(done).toMatchObject({
      cSteps: String(result.steps), cObstacles: String(result.obstaclesDetected), cFitness: String(result.fitness.maze),
    });
  });

  test('steps count one per frame; moves, turns, obstacles and bumps never go down', () => {
    live.forEach((row, i) => expect(row.cSteps).toBe(i + 1));
    for (const key of ['cMoves', 'cTurns', 'cObstacles', 'cBumps']) expectNonDecreasing(live, key);
    expect(live[0].cObstacles).toBe(0); // it turns first, without looking
    expect(live.filter((row, i) => i > 0 && row.cObstacles > live[i - 1].cObstacles).length).toBeGreaterThan(0);
  });

  test('the live fitness is the maze fitness of the counts so far, with the run\'s budget', () => {
    live.forEach((row) => {
      const expected = mazeFitness({ maxSteps: BUDGET, steps: row.cSteps, obstaclesDetected: row.cObstacles, goalReached: row.cGoal, turns: row.cTurns });
      expect(row.cFitness).toBe(expected);
    });
    // It only falls until the goal, which adds its bonus on the last frame.
    const beforeGoal = live.slice(0, -1);
    for (let i = 1; i < beforeGoal.length; i++) expect(beforeGoal[i].cFitness).toBeLessThan(beforeGoal[i - 1].cFitness);
    expect(live[live.length - 1].cGoal).toBe(true);
    expect(live.slice(0, -1).some((row) => row.cGoal)).toBe(false);
  });

  test('the codelength is the program\'s result from the first frame on', () => {
    const shown = finishedRows(arena, episode).cCodelength;
    expect(Number(shown)).toBeCloseTo(result.fitness.codelength, 0);
    const ready = counterRows(arena, { episode, index: -1, finished: false }, t);
    expect(value(ready, 'cCodelength')).toBe(shown);
    expect(value(ready, 'cSteps')).toBe('0');
    expect(value(ready, 'cFitness')).toBe(String(BUDGET)); // nothing spent yet
    for (const row of live) expect(row.cCodelength).toBe(Number(shown));
  });
});

describe('counters during a Santa Fe replay', () => {
  const arena = getArena('santa-fe');
  const episode = episodeOf(example('santa-fe-ant'), 'santa-fe', 600);
  const live = liveReplay(arena, episode);

  test('food eaten counts up frame by frame, one pellet at a time, to the result', () => {
    expect(episode.result.foodEaten).toBe(89);
    const eatenOn = live.map((row, i) => row.cFood - (i === 0 ? 0 : live[i - 1].cFood));
    expect(eatenOn.every((n) => n === 0 || n === 1)).toBe(true);
    expect(eatenOn.filter((n) => n === 1)).toHaveLength(89);
    expect(live[live.length - 1].cFood).toBe(episode.result.foodEaten);
  });

  test('at the last frame the live rows equal the finished rows', () => {
    const last = counterRows(arena, { episode, index: episode.frames.length - 1, finished: false }, t);
    const done = finishedRows(arena, episode);
    for (const row of last) expect([row.key, row.value]).toEqual([row.key, done[row.key]]);
    expect(done.cFood).toBe('89');
  });
});

describe('counters at the beginner level', () => {
  const { createI18n } = require('../../../app/renderer/i18n');
  test.each([['en', 'How surprising', '89 of 89'], ['de', 'Wie überraschend', '89 von 89'], ['fr', 'À quel point surprenant', '89 sur 89']])(
    'in %s: no fitness, the codelength is "%s", the food "%s"', (language, surprising, food) => {
      const words = createI18n(language).t;
      const arena = getArena('santa-fe');
      const episode = episodeOf(example('santa-fe-ant'), 'santa-fe', 600);
      const rows = counterRows(arena, { episode, index: episode.frames.length - 1, finished: true }, words, 'beginner', language);
      expect(rows.map((r) => r.key)).not.toContain('cFitness');
      // The score's decimal mark is the language's: 21644.4 in English, 21644,4 in German and French.
      const mark = language === 'en' ? '\\.' : ',';
      expect(rows.find((r) => r.key === 'cCodelength')).toMatchObject({ label: surprising, value: expect.stringMatching(new RegExp(`^\\d+${mark}\\d$`)) });
      expect(value(rows, 'cFood')).toBe(food);
      for (const row of rows) expect(row.label).not.toMatch(/fitness|codel|longueur de code/i);
      const expert = counterRows(arena, { episode, index: episode.frames.length - 1, finished: true }, words, 'expert');
      expect(expert.map((r) => r.key)).toContain('cFitness');
      expect(value(expert, 'cFood')).toBe('89');
    });
});

describe('counter rows', () => {
  test('tallying the whole replay gives the result counters', () => {
    const { frames, result } = episodeOf(parse('ifelse (obstacle-ahead?) [right] [forward] left forward'), 'maze1', 120);
    const tally = tallyFrames(frames, frames.length - 1);
    for (const field of ['steps', 'moves', 'turns', 'obstaclesDetected', 'bumps', 'foodEaten', 'goalReached']) {
      expect([field, tally[field]]).toEqual([field, result[field]]);
    }
  });

  test('food is counted only in arenas with food, before a run as well', () => {
    const keys = (arenaName) => counterRows(getArena(arenaName), { episode: null, index: -1, finished: false }, t).map((r) => r.key);
    expect(keys('maze1')).not.toContain('cFood');
    expect(keys('santa-fe')).toContain('cFood');
    expect(counterRows(getArena('santa-fe'), { episode: null, index: -1, finished: false }, t).every((r) => r.value === '–')).toBe(true);
  });

  test('renders rows into a definition list and reuses its items', () => {
    const dl = document.createElement('dl');
    renderCounters(dl, [{ key: 'cSteps', label: 'Steps', value: '3' }, { key: 'cGoal', label: 'Goal', value: 'yes!', good: true }]);
    const first = dl.children[0];
    renderCounters(dl, [{ key: 'cSteps', label: 'Steps', value: '4' }]);
    expect(dl.children).toHaveLength(1);
    expect(dl.children[0]).toBe(first);
    expect(first.querySelector('dd').textContent).toBe('4');
  });

  test('a redraw with the same values changes nothing in the DOM (each frame of a replay redraws them)', () => {
    const dl = document.createElement('dl');
    const rows = [{ key: 'cSteps', label: 'Steps', value: '3' }, { key: 'cGoal', label: 'Goal', value: 'yes!', good: true }];
    renderCounters(dl, rows);
    const changes = [];
    new MutationObserver((records) => changes.push(...records)).observe(dl, { subtree: true, childList: true, attributes: true, characterData: true });
    renderCounters(dl, rows.map((r) => ({ ...r })));
    renderCounters(dl, [rows[0], { ...rows[1], value: 'no', good: false }]);
    return Promise.resolve().then(() => {
      // Only the second row's class and value changed: one attribute, and its text node rewritten in place.
      expect(changes.map((c) => c.type).sort()).toEqual(['attributes', 'characterData']);
      expect(dl.children[1].className).toBe('');
      expect(dl.children[1].querySelector('dd').textContent).toBe('no');
    });
  });
});

test('counting resumes where the last redraw stopped, and a step back (Reset, seeking) counts afresh: same tallies either way', () => {
  const { frames } = episodeOf(example('maze1-solution'), 'maze1', 300);
  const fresh = (index) => tallyFrames(frames.slice(), index); // a copy: nothing counted before
  for (const index of [40, 41, 120, 10, 10, 150, frames.length - 1, frames.length + 5, -1, 0]) {
    expect([index, tallyFrames(frames, index)]).toEqual([index, fresh(index)]);
  }
  expect(tallyFrames(frames, -1)).toMatchObject({ steps: 0, moves: 0, goalReached: false });
});
