'use strict';
const fs = require('fs');
const path = require('path');
const { parseGrammar } = require('../../evolver/grammar');
const { mapGenome } = require('../../evolver/mapper');
const { reverseMap } = require('../../evolver/reverse');
const { createRandom } = require('../../evolver/random');

const MAZE = parseGrammar(fs.readFileSync(path.join(__dirname, '../../grammars/maze.bnf'), 'utf8'), { source: 'maze.bnf' });
const INT = parseGrammar('<Int> ::= <Int><Digit> | <Digit>\n<Digit> ::= 0|1|2|3|4|5|6|7|8|9');

describe('reverseMap', () => {
  test('round-trips the phenotypes of random genomes (maze grammar, with and without consume-unit)', () => {
    const random = createRandom(7);
    let checked = 0;
    for (const consumeUnit of [false, true]) {
      for (let i = 0; i < 300; i++) {
        const genome = Array.from({ length: 4 + random.int(30) }, () => random.int(256));
        const forward = mapGenome(MAZE, genome, { maxWraps: 2, consumeUnit });
        if (!forward.valid) continue;
        const back = reverseMap(MAZE, forward.phenotype, { consumeUnit, random });
        expect(back.every((c) => c >= 0 && c <= 255)).toBe(true);
        expect(mapGenome(MAZE, back, { consumeUnit }).phenotype).toBe(forward.phenotype);
        checked++;
      }
    }
    expect(checked).toBeGreaterThan(200);
  });

  test("reads the thesis's Maze III solution as written (case, _ and spacing differ from the grammar)", () => {
    const text = 'ifelse (ROBOT::OBSTACLE-AHEAD?) [ROBOT::LEFT][ROBOT::FORWARD] ifelse (ROBOT::OBSTACLE_AHEAD?) '
      + '[ROBOT::LEFT][ROBOT::FORWARD] ROBOT::LEFT ifelse (ROBOT::OBSTACLE-AHEAD?) [ROBOT::LEFT][ROBOT::FORWARD] ROBOT::RIGHT';
    const genome = reverseMap(MAZE, text);
    expect(mapGenome(MAZE, genome).phenotype).toBe('ifelse (robot::obstacle-ahead?) [ robot::left ] [ robot::forward ] '
      + 'ifelse (robot::obstacle-ahead?) [ robot::left ] [ robot::forward ] robot::left '
      + 'ifelse (robot::obstacle-ahead?) [ robot::left ] [ robot::forward ] robot::right');
  });

  test('with ignoreParens it accepts a printer that drops the parentheses', () => {
    const genome = reverseMap(MAZE, 'ifelse obstacle-ahead? [ right ] [ forward ]\nleft ; a comment', { ignoreParens: true });
    expect(mapGenome(MAZE, genome).phenotype).toBe('ifelse (robot::obstacle-ahead?) [ robot::right ] [ robot::forward ] robot::left');
  });

  test('codons respect [minCodon, maxCodon] and select the same alternatives', () => {
    const genome = reverseMap(INT, '9071', { minCodon: 100, maxCodon: 140, random: createRandom(1) });
    expect(genome.every((c) => c >= 100 && c <= 140)).toBe(true);
    expect(mapGenome(INT, genome).phenotype).toBe('9071');
    expect(() => reverseMap(INT, '9', { minCodon: 0, maxCodon: 5 })).toThrow(/no codon in \[0, 5\] selects alternative 10 of <Digit>/);
  });

  test('a program the grammar cannot derive is a clear user-facing error', () => {
    expect(() => reverseMap(MAZE, 'forward forward')).toThrow(/cannot derive this program: its very start does not match/);
    expect(() => reverseMap(MAZE, 'left beep')).toThrow(/stops matching after 'left'/);
  });
});
