'use strict';
// "Use the blocks in my toolbox": every program the generated grammar derives parses, opens as
// blocks that are all in the toolbox (or the shadows its entries carry), and reads back the same.
const lang = require('../../lang');
const { mapGenome } = require('../../evolver');
const { createRandom } = require('../../evolver/random');
const { astToWorkspace, workspaceToAst } = require('../../blocks');
const { levelGrammar, offeredWords, offeredBlockTypes } = require('../../blocks/level-grammar');

function blockTypesOf(workspaceJson) {
  const blocks = [];
  const shadows = [];
  const walk = (b, isShadow) => {
    if (!b) return;
    (isShadow ? shadows : blocks).push(b.type);
    for (const input of Object.values(b.inputs || {})) {
      walk(input.block, false);
      walk(input.shadow, true);
    }
    if (b.next) walk(b.next.block, false);
  };
  for (const b of workspaceJson.blocks.blocks) walk(b, false);
  return { blocks, shadows };
}

function derivations(grammar, count, seed) {
  const random = createRandom(seed);
  const out = [];
  for (let i = 0; i < count; i++) {
    const genome = Array.from({ length: 10 + random.between(0, 60) }, () => random.between(0, 255));
    const { valid, phenotype } = mapGenome(grammar, genome, { maxWraps: 10 });
    if (valid) out.push(phenotype);
  }
  return out;
}

describe.each(['beginner', 'expert'])('the %s toolbox grammar', (level) => {
  const { grammar, text } = levelGrammar(level);
  const offered = offeredBlockTypes(level);
  const programs = derivations(grammar, 300, level.length);

  test('derives plenty of distinct programs (random genomes; the recursive ones may run out of wraps)', () => {
    expect(programs.length).toBeGreaterThan(100);
    expect(new Set(programs).size).toBeGreaterThan(80);
  });

  test('every derivation parses, opens as toolbox blocks only, and reads back as the same program', () => {
    for (const phenotype of programs) {
      const ast = lang.parse(phenotype, { source: phenotype });
      const json = astToWorkspace(ast);
      const { blocks, shadows } = blockTypesOf(json);
      for (const type of blocks) {
        if (!offered.blocks.has(type)) throw new Error(`'${phenotype}' needs block ${type}, not in the ${level} toolbox`);
      }
      for (const type of shadows) {
        if (!offered.shadows.has(type)) throw new Error(`'${phenotype}' needs shadow ${type}, not in the ${level} toolbox`);
      }
      expect(lang.print(workspaceToAst(json))).toBe(lang.print(ast));
    }
  });

  test('its BNF text (the teacher view) is the same grammar', () => {
    const reparsed = require('../../evolver').parseGrammar(text, { source: 'shown' });
    const genome = [7, 200, 13, 99, 42, 5, 250, 31];
    expect(mapGenome(reparsed, genome, { maxWraps: 10 })).toEqual(mapGenome(grammar, genome, { maxWraps: 10 }));
  });
});

test('the beginner grammar leaves out what beginners cannot see; the expert one uses it', () => {
  const beginner = levelGrammar('beginner').text;
  const expert = levelGrammar('expert').text;
  for (const word of ["'if '", "'while '", "'turn-around'", "'left '<angle>", 'distance', "'not '"]) {
    expect(beginner).not.toContain(word);
    expect(expert).toContain(word);
  }
  expect(beginner).toContain("'colour-ahead? '<colour>");
});

test('the toolbox blocks become language words: a turn-by block is the turn with its argument', () => {
  expect(offeredWords('beginner')).toEqual({
    primitives: [
      { name: 'forward', argument: false }, { name: 'backward', argument: false }, { name: 'left', argument: false },
      { name: 'right', argument: false }, { name: 'obstacle-ahead?', argument: false }, { name: 'colour-ahead?', argument: true },
    ],
    control: ['ifelse', 'repeat'], comparisons: false, not: false, andOr: false,
  });
  const expert = offeredWords('expert');
  expect(expert).toMatchObject({ control: ['if', 'ifelse', 'while', 'repeat', 'forever'], comparisons: true, not: true, andOr: true });
  expect(expert.primitives.filter((p) => p.name === 'left')).toEqual([{ name: 'left', argument: false }, { name: 'left', argument: true }]);
});
