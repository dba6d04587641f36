'use strict';
// Issue 15, point 6: printing then re-reading gives the same program, for every program the
// parser accepts — a property over generated texts in every spelling people and grammars use.
const lang = require('../../lang');
const { createTextGenerator } = require('../../lang/testing/random-text');

const withoutLoc = (x) => {
  if (Array.isArray(x)) return x.map(withoutLoc);
  if (x && typeof x === 'object') return Object.fromEntries(Object.entries(x).filter(([k]) => k !== 'loc').map(([k, v]) => [k, withoutLoc(v)]));
  return x;
};

function roundTrips(text) {
  const ast = lang.parse(text);
  const printed = lang.print(ast);
  const again = lang.parse(printed);
  expect(withoutLoc(again)).toEqual(withoutLoc(ast)); // toEqual tells -0 from 0
  expect(lang.print(again)).toBe(printed);
}

test.each([
  ['set İ 5'], ['set i\u0307 5\nforward'], [':İ'.replace(':', 'left :')], ['set ǅungla 2 left :ǅungla'],
  ['left -0'], ['set a 3 - -0'], ['set x 123456789012345678901234'],
])('%j round-trips', (text) => roundTrips(text));

test.each([
  ['set — 0', "line 1, col 5: '—' can't be the name of a variable: a name starts with a letter (this one reads as '-')"],
  ['set _ß distance', "line 1, col 5: '_ß' can't be the name of a variable: a name starts with a letter (this one reads as '-ß')"],
  ['to _0\nend', "line 1, col 4: '_0' can't be the name of a procedure: a name starts with a letter (this one reads as '-0')"],
  ['left 1e999', "line 1, col 6: '1e999' is too large a number"],
])('%j is refused: it could not be printed back', (text, message) => {
  expect(() => lang.parse(text)).toThrow(message);
});

test('every generated program the parser accepts prints and reads back the same', () => {
  let seed = 20261221;
  const random = () => { seed = (Math.imul(seed, 1103515245) + 12345) >>> 0; return seed / 4294967296; };
  const program = createTextGenerator(random);
  let accepted = 0;
  for (let i = 0; i < 3000; i++) {
    const text = program();
    let ast;
    try {
      ast = lang.parse(text);
    } catch (err) {
      expect(err.userFacing).toBe(true); // refused with a message, never a crash
      continue;
    }
    accepted += 1;
    const printed = lang.print(ast);
    let again;
    try {
      again = lang.parse(printed);
    } catch (err) {
      throw new Error(`${JSON.stringify(text)} printed as ${JSON.stringify(printed)} does not read back: ${err.message}`);
    }
    expect(withoutLoc(again)).toEqual(withoutLoc(ast));
    expect(lang.print(again)).toBe(printed);
  }
  expect(accepted).toBeGreaterThan(300); // the generator mostly writes programs, not noise
});
