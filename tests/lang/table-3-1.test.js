'use strict';
// The Table 3.1 words of the language: every spelling parses to the canonical word, which the
// printer writes back; they compile and run on the machine like any action or reporter.
const { parse, print, compile, createMachine } = require('../../lang');
const { primitiveNamed } = require('../../lang/primitives');

test.each([
  ['heading', ['heading', 'angle-data', 'ROBOT::ANGLE-DATA', 'robot::angle_data', 'HEADING']],
  ['tacho', ['tacho', 'tacho-data', 'ROBOT::TACHO-DATA', 'ROBOT::TACHO_DATA']],
  ['error?', ['error?', 'errors?', 'get-errors', 'ROBOT::GET-ERRORS', 'robot::get_errors']],
])('%s: every spelling reads as the reporter and prints canonically', (name, spellings) => {
  for (const word of spellings) {
    const ast = parse(`if ${word} = ${word} [ forward ]`);
    expect(ast.body[0].cond.left).toMatchObject({ type: 'Sensor', name });
    expect(print(ast)).toBe(`if ${name} = ${name} [ forward ]\n`);
  }
});

test('terminate, in its spellings, is an action of its own', () => {
  for (const word of ['terminate', 'ROBOT::TERMINATE', 'end-program', 'END_PROGRAM']) {
    expect(parse(`forward ${word}`).body[1]).toMatchObject({ type: 'Action', name: 'terminate' });
  }
  expect(print(parse('terminate'))).toBe('terminate\n');
});

test('the thesis names of the older reporters are accepted too', () => {
  expect(print(parse('if ROBOT::BUMP-DATA [ backward ] if colour-data = red [ beep ] if ultrasonic-data < 3 [ stop ]')))
    .toBe('if bumped? [ backward ]\nif colour = red [ beep ]\nif distance < 3 [ stop ]\n');
});

test('the table says what each stands for in Table 3.1, and what evolution never gets', () => {
  expect(['heading', 'tacho', 'error?', 'terminate'].map((n) => primitiveNamed(n).nxtlogo))
    .toEqual(['angle-data', 'tacho-data', 'get-errors', 'terminate']);
  expect(['heading', 'tacho', 'error?', 'terminate'].map((n) => primitiveNamed(n).evolve !== false)).toEqual([true, true, false, false]);
  expect([primitiveNamed('heading').returns, primitiveNamed('tacho').returns, primitiveNamed('error?').returns]).toEqual(['number', 'number', 'boolean']);
});

test('the machine asks sense() for them and performs terminate as an action', () => {
  const asked = [];
  const readings = { heading: 90, tacho: 143, 'error?': false };
  const machine = createMachine(compile(parse('ifelse heading = 90 and tacho > 100 and not error? [ terminate ] [ forward ]')), {
    sense: (name) => { asked.push(name); return readings[name]; },
  });
  expect(machine.next().name).toBe('terminate');
  expect(asked).toEqual(['heading', 'tacho', 'error?']);
  readings.heading = 89;
  expect(machine.next().name).toBe('forward');
});

test('heading and tacho stay usable as parts of longer names', () => {
  const ast = parse('set heading-wanted heading + 90 set tacho-at-start tacho forward');
  expect(ast.body[0]).toMatchObject({ type: 'Set', name: 'heading-wanted' });
  expect(() => parse('set heading 5')).toThrow(/'heading' is a built-in word and can't be a variable name/);
});
