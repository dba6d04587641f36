'use strict';
// The thesis's published programs must parse verbatim and run.
const fs = require('fs');
const path = require('path');
const { parse, print, compile, createMachine } = require('../../lang');

const EXAMPLES = path.join(__dirname, '..', '..', 'examples');
const read = (name) => fs.readFileSync(path.join(EXAMPLES, name), 'utf8');

function actions(text, sense, n) {
  const machine = createMachine(compile(parse(text)), { sense, random: () => 0.5 });
  return Array.from({ length: n }, () => {
    const a = machine.next();
    return a.arg === undefined ? a.name : `${a.name} ${a.arg}`;
  });
}

describe('thesis programs', () => {
  test('Maze III solution: mixed - and _, ROBOT:: prefix, upper case', () => {
    const ast = parse(read('maze3-solution.txt'));
    expect(print(ast)).toBe([
      'ifelse obstacle-ahead? [ left ] [ forward ]',
      'ifelse obstacle-ahead? [ left ] [ forward ]',
      'left',
      'ifelse obstacle-ahead? [ left ] [ forward ]',
      'right',
      '',
    ].join('\n'));
    // Obstacle always ahead: each ifelse turns left.
    expect(actions(read('maze3-solution.txt'), () => true, 6)).toEqual(['left', 'left', 'left', 'left', 'right', 'left']);
    expect(actions(read('maze3-solution.txt'), () => false, 6)).toEqual(['forward', 'forward', 'left', 'forward', 'right', 'forward']);
  });

  test('Maze I and II solutions parse into the expected number of statements', () => {
    expect(parse(read('maze1-solution.txt')).body).toHaveLength(18);
    expect(parse(read('maze2-solution.txt')).body).toHaveLength(6);
  });

  test('listing 5.5: named colour sensors with angles', () => {
    const ast = parse(read('listing-5-5.txt'));
    expect(ast.body[0].cond).toMatchObject({ type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Colour', name: 'green' } });
    const onGreen = (name, arg) => name === 'colour-ahead?' && arg === 'green';
    expect(actions(read('listing-5-5.txt'), onGreen, 4)).toEqual(['left 90', 'forward', 'left 90', 'forward']);
  });

  test('listing 5.7: NetLogo colour numbers reach the robot as colour names', () => {
    const ast = parse(read('listing-5-7.txt'));
    expect(ast.body[1].cond).toMatchObject({ type: 'Sensor', name: 'colour-ahead?', arg: { type: 'Number', value: 5 } });
    const asked = [];
    const sense = (name, arg) => { asked.push(arg); return arg === 'grey'; };
    expect(actions(read('listing-5-7.txt'), sense, 4)).toEqual(['forward', 'right 25', 'forward', 'forward']);
    expect(asked).toEqual(['grey', 'green']);
  });
});
