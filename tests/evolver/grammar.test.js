'use strict';
const { parseGrammar, analyseGrammarText, grammarFromObject, grammarToBnf } = require('../../evolver/grammar');
const { mapGenome } = require('../../evolver/mapper');

const altTexts = (g, name) => g.rules[g.index.get(name)].alts
  .map((alt) => alt.map((s) => (s >= 0 ? `<${g.rules[s].name}>` : g.terminals[~s])).join(''));

describe('parseGrammar: PonyGE2 syntax', () => {
  test('first rule is the start; alternatives continue on following lines; comments are dropped', () => {
    const g = parseGrammar('# a comment\n<a> ::= x <b> | y   # trailing\n   | z\n<b>::=1|2\n');
    expect(g.rules.map((r) => r.name)).toEqual(['a', 'b']);
    expect(altTexts(g, 'a')).toEqual(['x <b>', 'y', 'z']);
    expect(altTexts(g, 'b')).toEqual(['1', '2']);
  });

  test('quoted text keeps |, # and <, joins with neighbours, and keeps its spaces', () => {
    const g = parseGrammar(`<a> ::= "x|y" 'a#b' | '<' z | ' padded ' | "it's"`);
    expect(altTexts(g, 'a')).toEqual(['x|y a#b', '< z', ' padded ', "it's"]);
  });

  test('a stray < is a terminal, \\n and \\t are escapes, whitespace-only alternatives are dropped', () => {
    const g = parseGrammar('<a> ::= a < b | line\\nnext\\tx |   | c');
    expect(altTexts(g, 'a')).toEqual(['a < b', 'line\nnext\tx', 'c']);
    expect(altTexts(parseGrammar("<a> ::= d <20 | '<x'"), 'a')).toEqual(['d <20', '<x']);
  });

  test('GE_RANGE:N expands to 0..N-1', () => {
    const g = parseGrammar('<n> ::= GE_RANGE:4 | x');
    expect(altTexts(g, 'n')).toEqual(['0', '1', '2', '3', 'x']);
  });

  test('multi-line alternatives are joined by one space', () => {
    const g = parseGrammar('<a> ::= ifelse (x)\n        [ y ] | z');
    expect(altTexts(g, 'a')).toEqual(['ifelse (x) [ y ]', 'z']);
  });

  test.each([
    ['<a> ::= <b>', /line 1, col 9: undefined non-terminal <b>/],
    ['<a> ::= x\n<b> ::=\n', /line 2, col 1: rule <b> has no alternatives/],
    ['<a> ::= "open', /line 1, col 9: unbalanced quote/],
    ['<a> ::= x\n<a> ::= y', /line 2, col 1: rule <a> is defined twice \(first at line 1, col 1\)/],
    ['<a> ::= <a> x | <b>\n<b> ::= <a>', /line 1, col 1: <a> can never derive a string of terminals/],
    ['hello\n<a> ::= x', /line 1, col 1: expected a rule/],
    ['', /no rules/],
    ['<a> ::= GE_RANGE:0', /GE_RANGE needs a positive whole number/],
    ['<s> ::= forward | <x', /line 1, col 19: expected '>' to close the non-terminal <x \(to mean the text, quote it: '<x'\)/],
    ['<s> ::= forward\n  | left <turn 90\n', /line 2, col 10: expected '>' to close the non-terminal <turn/],
  ])('%j is refused with a located message', (text, message) => {
    expect(() => parseGrammar(text, { source: 'g.bnf' })).toThrow(message);
    try { parseGrammar(text, { source: 'g.bnf' }); } catch (err) {
      expect(err.userFacing).toBe(true);
      expect(err.message).toMatch(/^g\.bnf/);
    }
  });

  test('analysis reports unreachable rules without refusing the grammar', () => {
    const { problems } = analyseGrammarText('<a> ::= x\n<lonely> ::= y');
    expect(problems).toEqual([{ severity: 'warning', message: expect.stringMatching(/<lonely> is unreachable/), line: 2, col: 1 }]);
  });

  test('depths and recursion are computed', () => {
    const g = parseGrammar('<e> ::= <e> + <t> | <t>\n<t> ::= x | ( <e> )');
    expect(g.rules.map((r) => [r.name, r.minDepth, r.recursive])).toEqual([['e', 2, true], ['t', 1, true]]);
    expect(g.altDepth[0]).toEqual([3, 2]);
    expect(g.altRecursive[1]).toEqual([false, true]);
  });
});

describe('grammarFromObject', () => {
  test('builds the same grammar as the text form, and prints back to BNF', () => {
    const fromText = parseGrammar('<code> ::= <op> | <code> <op>\n<op> ::= left | right');
    const fromObject = grammarFromObject({ rules: { code: ['<op>', '<code> <op>'], op: [[{ terminal: 'left' }], 'right'] } });
    const genome = [1, 1, 0, 0, 1, 0];
    expect(mapGenome(fromObject, genome).phenotype).toBe(mapGenome(fromText, genome).phenotype);
    const reparsed = parseGrammar(grammarToBnf(fromObject));
    expect(mapGenome(reparsed, genome).phenotype).toBe('left right left');
  });

  test('names the bad field', () => {
    expect(() => grammarFromObject({ rules: { a: 'x' } })).toThrow(/rules\.a: expected an array/);
    expect(() => grammarFromObject({ rules: { a: [[{ foo: 1 }]] } })).toThrow(/rules\.a\[0\]\[0\]: expected \{terminal/);
    expect(() => grammarFromObject({ start: 'b', rules: { a: ['x'] } })).toThrow(/start rule <b>/);
    expect(() => grammarFromObject({ rules: { a: ['<zz>'] } })).toThrow(/undefined non-terminal <zz>/);
  });
});
