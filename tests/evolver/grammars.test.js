'use strict';
// Every shipped grammar: clean under `grammar check`, and its phenotypes are programs the
// behaviour language parses (many random genomes each), and they reverse-map.
const lang = require('../../lang');
const { loadGrammar, analyseGrammarFile, shippedGrammars } = require('../../evolver/files-node');
const { mapGenome } = require('../../evolver/mapper');
const { reverseMap } = require('../../evolver/reverse');
const { createRandom } = require('../../evolver/random');

const EXPECTED = ['all-blocks', 'colours-example1', 'colours-example2', 'colours-initial', 'grid-maze', 'maze', 'santa-fe'];

test('the shipped grammars are the ones documented', () => {
  expect(shippedGrammars()).toEqual(EXPECTED);
});

describe.each(EXPECTED)('grammar %s', (name) => {
  const grammar = loadGrammar(name);

  test('has no errors or warnings', () => {
    expect(analyseGrammarFile(name).problems).toEqual([]);
  });

  test('maps random genomes to programs the language parses, which reverse-map', () => {
    const random = createRandom(name.length);
    let valid = 0;
    for (let i = 0; i < 400; i++) {
      const genome = Array.from({ length: 5 + random.int(80) }, () => random.int(256));
      const { phenotype } = mapGenome(grammar, genome, { maxWraps: 10 });
      if (phenotype === null) continue;
      valid++;
      expect(() => lang.parse(phenotype)).not.toThrow();
      if (i % 20 === 0 && phenotype.length < 2000) {
        expect(mapGenome(grammar, reverseMap(grammar, phenotype)).phenotype).toBe(phenotype);
      }
    }
    expect(valid).toBeGreaterThan(100);
  });
});

test("the thesis's published solutions reverse-map with their grammars (listings 5.5, 5.7, Maze II)", () => {
  const cases = [
    ['maze', 'ifelse (ROBOT::OBSTACLE-AHEAD?) [ROBOT::RIGHT][ROBOT::FORWARD] ROBOT::RIGHT ifelse (ROBOT::OBSTACLE_AHEAD?) [ROBOT::LEFT][ROBOT::FORWARD] ifelse (ROBOT::OBSTACLE_AHEAD?) [ROBOT::RIGHT][ROBOT::FORWARD] ifelse (ROBOT::OBSTACLE_AHEAD?) [ROBOT::LEFT][ROBOT::FORWARD] ROBOT::LEFT'],
    ['colours-example1', 'ifelse (ROBOT::COLOUR-AHEAD-GREEN?)\n  [ ROBOT::LEFT 90 ][ ROBOT::FORWARD ]\nifelse (ROBOT::COLOUR-AHEAD-WHITE?)\n  [ ROBOT::RIGHT 90 ][ ROBOT::FORWARD ]'],
    ['colours-example2', 'ROBOT::FORWARD ifelse (ROBOT::COLOUR_AHEAD? 5 ) [ ROBOT::RIGHT 25 ] [ ROBOT::FORWARD ]\nifelse (ROBOT::COLOUR-AHEAD? 55 ) [ ROBOT::LEFT 75 ] [ ROBOT::FORWARD ] ROBOT::FORWARD'],
  ];
  for (const [name, text] of cases) {
    const grammar = loadGrammar(name);
    const phenotype = mapGenome(grammar, reverseMap(grammar, text)).phenotype;
    expect(lang.print(lang.parse(phenotype))).toBe(lang.print(lang.parse(text)));
  }
});
