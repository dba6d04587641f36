'use strict';
// Golden files for every example: its canonical text and its first 40 actions under the
// scripted sensors. Regenerate after an intended change with:
//   UPDATE_GOLDEN=1 npx jest tests/lang/golden.test.js
// and review the diff of tests/lang/golden/ before committing.
const fs = require('fs');
const path = require('path');
const { parse, print, compile, createMachine } = require('../../lang');
const { createRandom } = require('../../lang/testing/random-ast');
const { scriptedRun } = require('./scripted-sensors');

const EXAMPLES = path.join(__dirname, '..', '..', 'examples');
const GOLDEN = path.join(__dirname, 'golden');
const UPDATE = process.env.UPDATE_GOLDEN === '1';
const examples = fs.readdirSync(EXAMPLES).filter((f) => f.endsWith('.txt')).sort();

function checkGolden(file, actual) {
  const target = path.join(GOLDEN, file);
  if (UPDATE) {
    fs.mkdirSync(GOLDEN, { recursive: true });
    fs.writeFileSync(target, actual);
    return;
  }
  if (!fs.existsSync(target)) throw new Error(`missing golden file ${file}; run UPDATE_GOLDEN=1 npx jest tests/lang/golden.test.js`);
  expect(actual).toBe(fs.readFileSync(target, 'utf8'));
}

test('there are examples, including every thesis program', () => {
  expect(examples).toEqual(expect.arrayContaining([
    'maze1-solution.txt', 'maze2-solution.txt', 'maze3-solution.txt', 'listing-5-5.txt', 'listing-5-7.txt',
    'line-follower.txt', 'subsumption-roamer.txt',
  ]));
});

describe.each(examples)('%s', (file) => {
  const text = fs.readFileSync(path.join(EXAMPLES, file), 'utf8');
  const base = file.replace(/\.txt$/, '');

  test('starts with a comment saying what it is', () => {
    expect(text.split('\n')[0]).toMatch(/^; \S.{20,}/);
  });

  test('canonical text matches the golden file', () => {
    checkGolden(`${base}.canonical.txt`, print(parse(text, { source: file })));
  });

  test('first 40 actions under the scripted sensors match the golden file', () => {
    const lines = scriptedRun(createMachine, compile(parse(text)), 40, createRandom(1));
    checkGolden(`${base}.actions.txt`, lines.join('\n') + '\n');
  });
});
