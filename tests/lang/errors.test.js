'use strict';
const { parse, compile, LangError } = require('../../lang');

function parseError(text, options) {
  try {
    parse(text, options);
  } catch (err) {
    return err;
  }
  throw new Error(`expected a parse error for: ${text}`);
}

describe('parse errors name the line, the column and what was expected', () => {
  test.each([
    ['unknown word with a suggestion', 'forward\nforwrd', 2, 1, /unknown word 'forwrd'; did you mean 'forward'\?/],
    ['unknown sensor with a suggestion', 'if obstacle-ahed? [ left ]', 1, 4, /did you mean 'obstacle-ahead\?'/],
    ['unknown word, nothing close', 'xyzzyplugh', 1, 1, /^line 1, col 1: unknown word 'xyzzyplugh'$/],
    ['missing ]', 'forward\nif bumped? [ left\n  right', 3, 8, /expected '\]' to close the '\[' at line 2, col 12, found end of program/],
    ['missing ] before end', 'to spin\n  repeat 4 [ left\nend', 3, 1, /expected '\]' to close the '\[' at line 2, col 12, found 'end'/],
    ['missing end', 'to spin\n  left\n', 3, 1, /expected 'end' to finish procedure 'spin' started at line 1, col 1, found end of program/],
    ['missing end before the next to', 'to a\n  left\nto b\n  right\nend', 3, 1, /expected 'end' to finish procedure 'a'/],
    ['end without to', 'forward\nend', 2, 1, /'end' without a matching 'to'/],
    [']' + ' without [', 'forward ]', 1, 9, /'\]' without a matching '\['/],
    ['bad number', 'left 12abc', 1, 6, /'12abc' is not a number/],
    ['bad number with two points', 'wait 1.2.3', 1, 6, /'1.2.3' is not a number/],
    ['too few inputs', 'to turn :a :b\n  left :a\nend\nturn 5', 4, 7, /procedure 'turn' takes 2 inputs \(:a :b\) but got 1; expected a value for :b, found end of program/],
    ['too many inputs', 'to turn :a\n  left :a\nend\nturn 5 6', 4, 8, /a number can't start a command \(procedure 'turn' takes 1 input: :a\)/],
    ['number after an action without argument', 'forward 3', 1, 9, /'forward' takes no number/],
    ['required argument missing', 'wait\nforward', 2, 1, /expected a number of milliseconds after 'wait', found 'forward'/],
    ['colour missing', 'if colour-ahead? [ left ]', 1, 18, /expected a colour .* after 'colour-ahead\?', found '\['/],
    ['missing )', 'if (bumped? [ left ]', 1, 13, /expected '\)' to close the '\(' at line 1, col 4/],
    ['missing block', 'if bumped? left', 1, 12, /expected '\[' to start the commands of 'if', found 'left'/],
    ['missing else block', 'ifelse bumped? [ left ]', 1, 24, /expected '\[' to start the commands of 'ifelse … \[ … \]'/],
    ['missing condition', 'if [ left ]', 1, 4, /expected a condition after 'if'/],
    ['reporter used as a command', 'obstacle-ahead?', 1, 1, /is a sensor question/],
    ['variable used as a command', ':x', 1, 1, /to change a variable write 'set x …'/],
    ['set with a colon', 'set :x 3', 1, 5, /without ':'/],
    ['set of a built-in word', 'set forward 3', 1, 5, /built-in word/],
    ['procedure named like a primitive', 'to left\nend', 1, 4, /'left' is a built-in action; pick another name/],
    ['procedure defined twice', 'to a\nend\nto a\nend', 3, 4, /procedure 'a' is already defined at line 1, col 1/],
    ['to inside a block', 'repeat 2 [ to a end ]', 1, 12, /expected '\]' to close the '\['/],
    ['unexpected character', 'forward @', 1, 9, /unexpected character '@'/],
    ['operator without its operand', 'set x 3 +', 1, 10, /expected a value after '\+'|expected a value/],
    ['action used as a value', 'set x forward', 1, 7, /expected a value for x, found 'forward'/],
  ])('%s', (_, text, line, col, message) => {
    const err = parseError(text);
    expect(err).toBeInstanceOf(LangError);
    expect(err.userFacing).toBe(true);
    expect({ line: err.line, col: err.col }).toEqual({ line, col });
    expect(err.message).toMatch(message);
    expect(err.message.startsWith(`line ${line}, col ${col}: `)).toBe(true);
    expect(typeof err.expected).toBe('string');
    expect(err.message).not.toMatch(/\n\s+at /); // no stack trace in the message
  });

  test('the source name leads the message', () => {
    const err = parseError('forwrd', { source: 'my-robot.txt' });
    expect(err.message).toBe("my-robot.txt: line 1, col 1: unknown word 'forwrd'; did you mean 'forward'?");
    expect(err.source).toBe('my-robot.txt');
  });
});

describe('compile checks ASTs made elsewhere (blocks)', () => {
  const program = (body, procedures = []) => ({ type: 'Program', body, procedures });
  test.each([
    ['unknown action', [{ type: 'Action', name: 'fly', id: 'b1' }], /unknown action 'fly'/],
    ['argument for an action without one', [{ type: 'Action', name: 'forward', arg: { type: 'Number', value: 1 }, id: 'b1' }], /takes no argument/],
    ['missing required argument', [{ type: 'Action', name: 'wait', id: 'b1' }], /needs an argument/],
    ['unknown sensor', [{ type: 'If', cond: { type: 'Sensor', name: 'smell?', id: 'b1' }, then: [] }], /unknown sensor 'smell\?'/],
    ['unknown colour', [{ type: 'If', cond: { type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Colour', name: 'mauve', id: 'b1' } }, then: [] }], /unknown colour 'mauve'/],
    ['unknown procedure', [{ type: 'Call', name: 'dance', args: [], id: 'b1' }], /unknown procedure 'dance'/],
    ['unknown statement type', [{ type: 'Jump', id: 'b1' }], /unknown statement type 'Jump'/],
    ['unknown operator', [{ type: 'Set', name: 'x', value: { type: 'Binary', op: '^', left: { type: 'Number', value: 1 }, right: { type: 'Number', value: 2 }, id: 'b1' } }], /unknown operator/],
  ])('%s', (_, statements, message) => {
    let err;
    try {
      compile(program(statements));
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(LangError);
    expect(err.message).toMatch(message);
    expect(err.nodeId).toBe('b1');
  });

  test('wrong number of inputs in a block-made call', () => {
    const proc = { type: 'Procedure', name: 'turn', params: ['a'], body: [] };
    expect(() => compile(program([{ type: 'Call', name: 'turn', args: [] }], [proc]))).toThrow(/takes 1 input\(s\) but got 0/);
  });
});

describe('absurd nesting is a LangError, not a JavaScript stack overflow', () => {
  test.each([
    ['nested blocks', 'repeat 2 ['.repeat(3000) + ']'.repeat(3000)],
    ['nested parentheses', 'set x ' + '('.repeat(3000) + '1' + ')'.repeat(3000)],
    ['a chain of prefix operators', 'set x ' + 'not '.repeat(3000) + 'true'],
    ['a very long operator chain', 'set x ' + '1 + '.repeat(3000) + '1'],
    ['sensors as each other\'s arguments', 'set x ' + 'colour-ahead? '.repeat(3000) + 'red'],
    ['a chain of random', 'set x ' + 'random '.repeat(3000) + '5'],
  ])('%s', (_, text) => {
    const err = parseError(text);
    expect(err).toBeInstanceOf(LangError);
    expect(err.message).toMatch(/more than 200 levels of nesting/);
  });

  test('ordinary depth is fine', () => {
    expect(() => compile(parse('set x ' + '(1 + '.repeat(50) + '1' + ')'.repeat(50)))).not.toThrow();
  });
});

describe('damaged programs', () => {
  test('any edit of an example either parses or gives a positioned LangError, never another error', () => {
    const fs = require('fs');
    const path = require('path');
    const { createRandom } = require('../../lang/testing/random-ast');
    const dir = path.join(__dirname, '..', '..', 'examples');
    const texts = fs.readdirSync(dir).map((f) => fs.readFileSync(path.join(dir, f), 'utf8'));
    const pieces = ['[', ']', '(', ')', ' ', '\n', '-', '5', '.', 'e', '+', ':', '?', 'to', 'end', 'if', 'x', '\u2014', '\u00e9', '\t', '"', '!', '=', '<', 'colour-ahead?', 'robot::', ';'];
    const random = createRandom(42);
    const outcomes = { parsed: 0, rejected: 0 };
    for (let k = 0; k < 3000; k++) {
      let text = texts[k % texts.length];
      for (let edits = 1 + Math.floor(random() * 3); edits > 0; edits--) {
        const at = Math.floor(random() * text.length);
        text = random() < 0.4
          ? text.slice(0, at) + text.slice(at + 1 + Math.floor(random() * 5))
          : text.slice(0, at) + pieces[Math.floor(random() * pieces.length)] + text.slice(at);
      }
      try {
        compile(parse(text));
        outcomes.parsed++;
      } catch (err) {
        if (!(err instanceof LangError)) throw new Error(`not a LangError for:\n${text}\n${err.stack}`);
        expect(err.userFacing).toBe(true);
        expect(err.line).toBeGreaterThan(0);
        expect(err.col).toBeGreaterThan(0);
        outcomes.rejected++;
      }
    }
    expect(outcomes.parsed).toBeGreaterThan(100); // the edits are not all fatal...
    expect(outcomes.rejected).toBeGreaterThan(100); // ...nor all harmless
  });
});
