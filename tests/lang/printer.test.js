'use strict';
const fs = require('fs');
const path = require('path');
const { parse, print } = require('../../lang');
const { randomProgram, withoutLocations } = require('../../lang/testing/random-ast');

const EXAMPLES = path.join(__dirname, '..', '..', 'examples');

describe('printer', () => {
  test.each(fs.readdirSync(EXAMPLES))('round trip is stable for %s', (file) => {
    const once = print(parse(fs.readFileSync(path.join(EXAMPLES, file), 'utf8')));
    expect(print(parse(once))).toBe(once);
  });

  test('parse(print(ast)) gives back 400 random ASTs exactly', () => {
    for (let seed = 1; seed <= 400; seed++) {
      const ast = randomProgram(seed, { maxDepth: 4, maxStatements: 4 });
      const back = withoutLocations(parse(print(ast)));
      // Cheap comparison first; toEqual (order-insensitive, with a diff) only when it differs.
      if (JSON.stringify(back) !== JSON.stringify(ast)) expect({ seed, ast: back }).toEqual({ seed, ast });
    }
  });

  test('canonical form: lower case, no prefix, procedures first, nested blocks indented', () => {
    const text = 'IF ROBOT::BUMPED? [ROBOT::BACKWARD repeat 2 [LEFT 45 Beep]] wiggle 10\nTO WIGGLE :A\n left :a right :a\nEND';
    expect(print(parse(text))).toBe([
      'to wiggle :a',
      '  left :a',
      '  right :a',
      'end',
      '',
      'if bumped? [',
      '  backward',
      '  repeat 2 [ left 45 beep ]',
      ']',
      'wiggle 10',
      '',
    ].join('\n'));
  });

  test('ifelse blocks go on separate lines when one of them does not fit on one', () => {
    expect(print(parse('ifelse bumped? [ forever [ left ] ] [ forward ]'))).toBe('ifelse bumped? [\n  forever [ left ]\n] [\n  forward\n]\n');
  });

  test('only the parentheses the grammar needs', () => {
    const cases = {
      'set x (1 + 2) * 3': 'set x (1 + 2) * 3',
      'set x 1 + (2 * 3)': 'set x 1 + 2 * 3',
      'set x 1 - (2 - 3)': 'set x 1 - (2 - 3)',
      'set x (1 - 2) - 3': 'set x 1 - 2 - 3',
      'set x not (bumped? and moving?)': 'set x not (bumped? and moving?)',
      'set x (not bumped?) and moving?': 'set x not bumped? and moving?',
      'set x (not bumped?) = false': 'set x (not bumped?) = false',
      'set x random (3 + 1)': 'set x random (3 + 1)',
      'if (colour-ahead? (55)) [ left ]': 'if colour-ahead? 55 [ left ]',
      'if (ROBOT::COLOUR-AHEAD-GREEN?) [ left ]': 'if colour-ahead? green [ left ]',
      'set x 2 * -5': 'set x 2 * -5',
    };
    for (const [input, output] of Object.entries(cases)) expect(print(parse(input))).toBe(output + '\n');
  });

  test('an empty program prints as empty text and empty blocks as [ ]', () => {
    expect(print(parse('; nothing but a comment'))).toBe('');
    expect(print(parse('repeat 3 [ ]'))).toBe('repeat 3 [ ]\n');
  });
});
