'use strict';
const { parseGrammar } = require('../../evolver/grammar');
const { mapGenome, bitsToCodons } = require('../../evolver/mapper');

const INT = parseGrammar('<Int> ::= <Int><Digit> | <Digit>\n<Digit> ::= 0|1|2|3|4|5|6|7|8|9');

describe('mapGenome: jGE conformance vectors (docs/evolver.md)', () => {
  test.each([
    ['0', 2, 0, null],
    ['01011111', 4, 0, '5'],
    ['01011110', 4, 0, '4'],
    ['010010100011000111111110', 4, 0, '154'],
    ['01001010001100011111', 4, 0, null],
    ['1100101000110001', 4, 1, '120'],
    ['001001000110', 2, 0, '012'],
    ['001001000110', 1, 0, '001'],
    ['11', 1, 0, '1'],
  ])('bits %s, k=%i, wraps=%i → %j', (bits, k, w, phenotype) => {
    const m = mapGenome(INT, bitsToCodons(bits, k), { maxWraps: w });
    expect(m.phenotype).toBe(phenotype);
    expect(m.valid).toBe(phenotype !== null);
  });
});

describe('mapGenome semantics', () => {
  const UNIT = parseGrammar('<s> ::= <a> <b>\n<a> ::= x\n<b> ::= p | q');

  test('standard GE reads no codon for a unit rule; consume-unit reads one', () => {
    expect(mapGenome(UNIT, [1])).toEqual({ valid: true, phenotype: 'x q', used: 1 });
    expect(mapGenome(UNIT, [0, 0, 1], { consumeUnit: true })).toEqual({ valid: true, phenotype: 'x q', used: 3 });
    expect(mapGenome(UNIT, [0, 0], { consumeUnit: true }).valid).toBe(false);
  });

  test('terminals are joined exactly as derived', () => {
    const g = parseGrammar("<s> ::= a<t>b | ' c '\n<t> ::= - | +");
    expect(mapGenome(g, [0, 1]).phenotype).toBe('a+b');
    expect(mapGenome(g, [1]).phenotype).toBe(' c ');
  });

  test('the empty genome maps only a grammar that needs no choice', () => {
    expect(mapGenome(INT, []).valid).toBe(false);
    expect(mapGenome(parseGrammar('<s> ::= <a> y\n<a> ::= x'), []).phenotype).toBe('x y');
  });

  test('wrapping re-reads from codon 0 and is bounded by maxWraps', () => {
    // <Int> chooses <Int><Digit> forever with even codons: never valid, however many wraps.
    expect(mapGenome(INT, [2, 4], { maxWraps: 50 })).toMatchObject({ valid: false, used: 102 });
    expect(mapGenome(INT, [0, 1, 7], { maxWraps: 0 }).valid).toBe(false);
    expect(mapGenome(INT, [0, 1, 7], { maxWraps: 1 }).phenotype).toBe('70');
  });

  test('is deterministic and never mutates the genome', () => {
    const genome = Object.freeze([9, 3, 14, 27, 5, 8, 1]);
    expect(mapGenome(INT, genome, { maxWraps: 3 })).toEqual(mapGenome(INT, genome, { maxWraps: 3 }));
  });

  test('bitsToCodons refuses a string that is not bits', () => {
    expect(() => bitsToCodons('0120', 2)).toThrow(/0s and 1s/);
  });
});
