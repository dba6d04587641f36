'use strict';
const { counterRows, renderCounters, tallyFrames } = require('../../../app/renderer/counters');
const { runEpisode } = require('../../../sim/episode');
const { getArena } = require('../../../sim/arenas');
const { parse } = require('../../../lang');

const t = (key) => key;
const value = (rows, key) => rows.find((r) => r.key === key).value;

describe('counters', () => {
  const arena = getArena('maze1');
  const program = parse('ifelse (obstacle-ahead?) [right] [forward] left forward');
  const traced = runEpisode({ program, arena, steps: 120, trace: true });
  const { frames, ...result } = traced;
  const episode = { frames, result };

  test('counting the frames of the whole replay gives the episode result', () => {
    const tally = tallyFrames(frames, frames.length - 1);
    expect(tally.steps).toBe(result.steps);
    expect(tally.moves).toBe(result.moves);
    expect(tally.turns).toBe(result.turns);
    expect(tally.bumps).toBe(result.bumps);
    expect(tally.goalReached).toBe(result.goalReached);
  });

  test('while replaying the rows count frames; once finished they are the result', () => {
    const live = counterRows(arena, { episode, index: 9, finished: false }, t);
    expect(value(live, 'cSteps')).toBe('10');
    expect(value(live, 'cFitness')).toBe('…');
    const done = counterRows(arena, { episode, index: frames.length - 1, finished: true }, t);
    expect(value(done, 'cSteps')).toBe(String(result.steps));
    expect(value(done, 'cObstacles')).toBe(String(result.obstaclesDetected));
    expect(value(done, 'cFitness')).toBe(String(result.fitness.maze));
    expect(Number(value(done, 'cCodelength'))).toBeCloseTo(result.fitness.codelength, 1);
  });

  test('food is counted only in arenas with food', () => {
    expect(counterRows(arena, { episode: null, index: -1, finished: false }, t).some((r) => r.key === 'cFood')).toBe(false);
    const santaFe = getArena('santa-fe');
    const ant = runEpisode({ program: parse('forward'), arena: santaFe, steps: 10, trace: true });
    const { frames: antFrames, ...antResult } = ant;
    const rows = counterRows(santaFe, { episode: { frames: antFrames, result: antResult }, index: antFrames.length - 1, finished: true }, t);
    expect(value(rows, 'cFood')).toBe(String(antResult.foodEaten));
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
});
