'use strict';
// The Santa Fe standard job of `npm run bench` (bench/measure.js), whole: the same seed must
// give the same search however the evolver is made faster — every generation's best, mean and
// invalid count, the evaluations, the best program (with its genome) and the galleries.
// Regenerate deliberately with UPDATE_GOLDEN=1 npx jest tests/evolver/santa-fe-job.
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');

const GOLDEN = path.join(__dirname, 'golden', 'santa-fe-standard-job.json');
const JOB = path.join(__dirname, 'fixtures', 'santa-fe-job.js');

test('the standard job (pop 500 × 50 generations, 615 steps, seed 1) gives exactly the recorded search', () => {
  const text = execFileSync(process.execPath, [JOB], { encoding: 'utf8' });
  if (process.env.UPDATE_GOLDEN === '1') fs.writeFileSync(GOLDEN, text);
  expect(text).toBe(fs.readFileSync(GOLDEN, 'utf8'));
}, 120000);
