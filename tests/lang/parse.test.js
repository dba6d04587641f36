'use strict';
const { parse, print } = require('../../lang');
const { withoutLocations } = require('../../lang/testing/random-ast');

const ast = (text) => withoutLocations(parse(text));
const body = (text) => ast(text).body;

describe('words', () => {
  test('case, - and _, dashes from PDFs and the ROBOT:: prefix do not matter', () => {
    const forms = ['obstacle-ahead?', 'OBSTACLE_AHEAD?', 'ROBOT::Obstacle-Ahead?', 'robot::obstacle\u2014ahead?'];
    for (const form of forms) {
      expect(body(`if ${form} [ forward ]`)[0].cond).toEqual({ type: 'Sensor', name: 'obstacle-ahead?' });
    }
  });

  test('terminals joined without a space split at the ROBOT:: prefix', () => {
    expect(body('ROBOT::FORWARDROBOT::LEFT robot::rightROBOT::RIGHT').map((s) => s.name)).toEqual(['forward', 'left', 'right', 'right']);
  });

  test('aliases and American spellings map to canonical names', () => {
    expect(body('fd bk lt rt move turn-left TURN_RIGHT').map((s) => s.name))
      .toEqual(['forward', 'backward', 'left', 'right', 'forward', 'left', 'right']);
    expect(body('if color-ahead-gray? [ stop ]')[0].cond).toEqual({ type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Colour', name: 'grey' } });
    expect(body('set c color')[0].value).toEqual({ type: 'Sensor', name: 'colour' });
  });

  test('positions are 1-based line and column of the first token', () => {
    const program = parse('; comment\n  forward\n\tifelse (bumped?) [left] [right]');
    expect(program.body[0].loc).toEqual({ line: 2, col: 3 });
    expect(program.body[1].loc).toEqual({ line: 3, col: 2 });
    expect(program.body[1].cond.loc).toEqual({ line: 3, col: 10 });
  });
});

describe('statements', () => {
  test('ifelse with a parenthesised condition and blocks written without spaces', () => {
    expect(body('ifelse (ROBOT::OBSTACLE-AHEAD?) [ROBOT::RIGHT][ROBOT::FORWARD]')).toEqual([{
      type: 'IfElse', cond: { type: 'Sensor', name: 'obstacle-ahead?' },
      then: [{ type: 'Action', name: 'right' }], else: [{ type: 'Action', name: 'forward' }],
    }]);
  });

  test('optional and required arguments', () => {
    expect(body('left left 30 wait 500 right (10 + 5) forward')).toEqual([
      { type: 'Action', name: 'left' },
      { type: 'Action', name: 'left', arg: { type: 'Number', value: 30 } },
      { type: 'Action', name: 'wait', arg: { type: 'Number', value: 500 } },
      { type: 'Action', name: 'right', arg: { type: 'Binary', op: '+', left: { type: 'Number', value: 10 }, right: { type: 'Number', value: 5 } } },
      { type: 'Action', name: 'forward' },
    ]);
  });

  test('colour-ahead? takes a name or a NetLogo number; named forms need none', () => {
    expect(body('if colour-ahead? 55 [ left 75 ]')[0].cond.arg).toEqual({ type: 'Number', value: 55 });
    expect(body('if colour-ahead? red [ left ]')[0].cond.arg).toEqual({ type: 'Colour', name: 'red' });
    expect(body('if ROBOT::COLOUR-AHEAD-WHITE? [ left ]')[0].cond).toEqual({ type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Colour', name: 'white' } });
  });

  test('repeat, forever, while (both forms), set and variables', () => {
    expect(body('repeat 3 [ forward ] forever [ beep ]')).toEqual([
      { type: 'Repeat', count: { type: 'Number', value: 3 }, body: [{ type: 'Action', name: 'forward' }] },
      { type: 'Forever', body: [{ type: 'Action', name: 'beep' }] },
    ]);
    const loop = { type: 'While', cond: { type: 'Binary', op: '<', left: { type: 'Sensor', name: 'distance' }, right: { type: 'Number', value: 10 } }, body: [{ type: 'Action', name: 'backward' }] };
    expect(body('while distance < 10 [ backward ]')).toEqual([loop]);
    expect(body('while [distance < 10] [ backward ]')).toEqual([loop]);
    expect(body('set Speed_Limit 3 repeat :speed-limit [ forward ]')).toEqual([
      { type: 'Set', name: 'speed-limit', value: { type: 'Number', value: 3 } },
      { type: 'Repeat', count: { type: 'Var', name: 'speed-limit' }, body: [{ type: 'Action', name: 'forward' }] },
    ]);
  });

  test('procedures may be used before they are defined; calls take one input per parameter', () => {
    const program = ast('zigzag 30 2\nto zigzag :angle :times\n  repeat :times [ left :angle right :angle ]\nend');
    expect(program.body).toEqual([{ type: 'Call', name: 'zigzag', args: [{ type: 'Number', value: 30 }, { type: 'Number', value: 2 }] }]);
    expect(program.procedures[0]).toMatchObject({ type: 'Procedure', name: 'zigzag', params: ['angle', 'times'] });
  });
});

describe('expressions', () => {
  const expr = (text) => body(`set v ${text}`)[0].value;

  test('precedence: or < and < not < comparison < + - < * /', () => {
    expect(print({ type: 'Program', procedures: [], body: [{ type: 'Set', name: 'v', value: expr('1 + 2 * 3 < 4 and not bumped? or true') }] }))
      .toBe('set v 1 + 2 * 3 < 4 and not bumped? or true\n');
    const e = expr('1 + 2 * 3 < 4 and not bumped? or true');
    expect(e.op).toBe('or');
    expect(e.left.op).toBe('and');
    expect(e.left.left.op).toBe('<');
    expect(e.left.left.left.right.op).toBe('*');
    expect(e.left.right).toEqual({ type: 'Not', arg: { type: 'Sensor', name: 'bumped?' } });
  });

  test('not applies to a whole comparison; parentheses leave no node', () => {
    expect(expr('not distance = 5')).toEqual({ type: 'Not', arg: { type: 'Binary', op: '=', left: { type: 'Sensor', name: 'distance' }, right: { type: 'Number', value: 5 } } });
    expect(expr('((3))')).toEqual({ type: 'Number', value: 3 });
  });

  test('minus: infix with spaces, negative numbers, unary minus on values', () => {
    expect(expr('10 - 4')).toMatchObject({ op: '-', left: { value: 10 }, right: { value: 4 } });
    expect(expr('3-5')).toMatchObject({ op: '-', left: { value: 3 }, right: { value: 5 } });
    expect(expr('-5')).toEqual({ type: 'Number', value: -5 });
    expect(expr('2 * -5')).toMatchObject({ op: '*', right: { value: -5 } });
    expect(expr('- :x')).toEqual({ type: 'Binary', op: '-', left: { type: 'Number', value: 0 }, right: { type: 'Var', name: 'x' } });
    expect(expr(':a-b')).toEqual({ type: 'Var', name: 'a-b' }); // words may contain '-'
  });

  test('numbers: leading zeros (grammar angles like 05), decimals, exponents', () => {
    expect(expr('05')).toEqual({ type: 'Number', value: 5 });
    expect(expr('9.9')).toEqual({ type: 'Number', value: 9.9 });
    expect(expr('1e+3')).toEqual({ type: 'Number', value: 1000 });
  });

  test('random takes one operand; true, false and colour names are values', () => {
    expect(expr('random 10 + 1')).toEqual({ type: 'Binary', op: '+', left: { type: 'Random', max: { type: 'Number', value: 10 } }, right: { type: 'Number', value: 1 } });
    expect(expr('colour = red or false')).toMatchObject({ op: 'or', left: { op: '=', right: { type: 'Colour', name: 'red' } }, right: { type: 'Bool', value: false } });
  });
});
