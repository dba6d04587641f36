'use strict';
// Golden trajectories: whole results (counters, scores, visits, path) for a few fixed
// (program, arena, seed) triples. A change to the simulator's behaviour shows up here first.
// Regenerate deliberately with UPDATE_GOLDEN=1 npx jest tests/sim/golden.
const fs = require('fs');
const path = require('path');
const { runEpisode } = require('../../sim/episode');
const { example, kozaAnt } = require('./programs');

const GOLDEN_DIR = path.join(__dirname, 'golden');
const CASES = [
  { file: 'maze1-solution.maze1.seed0.json', program: () => example('maze1-solution'), arena: 'maze1', seed: 0, steps: 300 },
  { file: 'maze3-solution.maze3.seed0.json', program: () => example('maze3-solution'), arena: 'maze3', seed: 0, steps: 600 },
  { file: 'listing-5-7.colour.seed2.json', program: () => example('listing-5-7'), arena: 'colour', seed: 2, steps: 300 },
  { file: 'subsumption-roamer.colour.seed1.json', program: () => example('subsumption-roamer'), arena: 'colour', seed: 1, steps: 300 },
  { file: 'koza.santa-fe.seed0.json', program: kozaAnt, arena: 'santa-fe', seed: 0, steps: 600 },
];

describe.each(CASES)('golden $file', ({ file, program, arena, seed, steps }) => {
  test('the result is exactly the recorded one', () => {
    const result = runEpisode({ program: program(), arena, seed, steps });
    const target = path.join(GOLDEN_DIR, file);
    const text = JSON.stringify(result, null, 1) + '\n';
    if (process.env.UPDATE_GOLDEN === '1') fs.writeFileSync(target, text);
    expect(text).toBe(fs.readFileSync(target, 'utf8'));
  });
});
