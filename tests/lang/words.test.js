'use strict';
const { canonicalWord, editDistance, closestWord } = require('../../lang/words');
const colours = require('../../lang/colours');
const { PRIMITIVES, primitive, primitiveNamed } = require('../../lang/primitives');

test('canonical words', () => {
  expect(canonicalWord('ROBOT::Obstacle_Ahead?')).toBe('obstacle-ahead?');
  expect(canonicalWord('turn\u2013around')).toBe('turn-around');
  expect(canonicalWord('robot')).toBe('robot');
});

test('edit distance counts inserts, deletes, substitutions and neighbour swaps', () => {
  expect(editDistance('forward', 'forward')).toBe(0);
  expect(editDistance('forwrd', 'forward')).toBe(1);
  expect(editDistance('fowrard', 'forward')).toBe(1);
  expect(editDistance('kitten', 'sitting')).toBe(3);
  expect(editDistance('', 'abc')).toBe(3);
});

test('closest word is only offered when it is a plausible typo', () => {
  const known = ['forward', 'backward', 'left', 'right'];
  expect(closestWord('rihgt', known)).toBe('right');
  expect(closestWord('lft', known)).toBe('left');
  expect(closestWord('banana', known)).toBeNull();
});

test('colour numbers and names', () => {
  expect(colours.colourNameOfNumber(55)).toBe('green');
  expect(colours.colourNameOfNumber(57.5)).toBe('green');
  expect(colours.colourNameOfNumber(5)).toBe('grey');
  expect(colours.colourNameOfNumber(9.9)).toBe('white');
  expect(colours.colourNameOfNumber(1)).toBe('black');
  expect(colours.colourNameOfNumber(135)).toBe('pink');
  expect(colours.colourNameOfNumber(155)).toBe('red'); // NetLogo colours wrap at 140
  for (const name of colours.COLOUR_NAMES) expect(colours.colourNameOfNumber(colours.colourNumber(name))).toBe(name);
  expect(colours.canonicalColourName('gray')).toBe('grey');
  expect(colours.canonicalColourName('mauve')).toBeNull();
});

test('colour matching by per-channel tolerance and nearest calibrated colour', () => {
  const table = { red: [215, 50, 41], green: [89, 176, 60] };
  expect(colours.colourMatches({ r: 200, g: 70, b: 50 }, 'red', table, 30)).toBe(true);
  expect(colours.colourMatches({ r: 180, g: 70, b: 50 }, 'red', table, 30)).toBe(false);
  expect(colours.colourMatches({ r: 215, g: 50, b: 41 }, 'blue', table, 30)).toBe(false);
  expect(colours.nearestColourName({ r: 100, g: 160, b: 70 }, table)).toBe('green');
});

test('the primitives table: every action and reporter once, with its aliases', () => {
  const names = PRIMITIVES.map((p) => p.name);
  expect(new Set(names).size).toBe(names.length);
  expect(primitive('fd')).toBe(primitiveNamed('forward'));
  expect(primitive('fly')).toBeUndefined();
  expect(() => primitiveNamed('fd')).toThrow(/no primitive named 'fd'/);
  expect(PRIMITIVES.filter((p) => p.action).map((p) => p.name)).toEqual(
    ['forward', 'backward', 'left', 'right', 'turn-around', 'stop', 'forward-until-bump', 'wait', 'beep', 'terminate']);
  for (const p of PRIMITIVES) if (!p.action) expect(['boolean', 'number', 'colour']).toContain(p.returns);
});
