'use strict';
// The evolver's direct path (a derivation's terminals → tokens → program) must give exactly the
// program the text path (phenotype text → tokenize → parse) gives, for every grammar we ship.
const lang = require('../../lang');
const { tokenize } = require('../../lang/tokenizer');
const { loadGrammar, shippedGrammars } = require('../../evolver/files-node');
const { parseGrammar } = require('../../evolver/grammar');
const { levelGrammar } = require('../../blocks/level-grammar');
const { LEVELS } = require('../../blocks/toolbox');
const { mapGenome } = require('../../evolver/mapper');
const { createRandom } = require('../../evolver/random');
const { createTerminalTokens } = require('../../evolver/terminal-tokens');
const { createFitness } = require('../../evolver/fitness');

const GENOMES_PER_GRAMMAR = 300;

// Token positions in a directly built program are those within each terminal: compare without them.
const withoutLoc = (value) => JSON.stringify(value, (key, v) => (key === 'loc' ? undefined : v));

function programOf(read) {
  try {
    return { program: read() };
  } catch (err) {
    if (!err.userFacing) throw err;
    return { error: true };
  }
}

/** The compiled program as data: instructions, constants, actions and flags. */
function compiledView(program) {
  const c = lang.compile(program);
  return withoutLoc({
    code: Array.from(c.code), numbers: Array.from(c.numbers), strings: c.strings,
    actions: c.actions.map((a) => [a.name, a.arg]), dynamic: c.dynamicActions.map((a) => a.name),
    idles: c.idles.length, procedures: c.procedures, globals: c.globals, stackSize: c.stackSize,
    hasState: c.hasState, usesRandom: c.usesRandom,
  });
}

const grammars = [
  ...shippedGrammars().map((name) => [name, loadGrammar(name)]),
  ...LEVELS.map((level) => [`${level} toolbox`, levelGrammar(level).grammar]),
];

describe.each(grammars)('grammar %s', (name, grammar) => {
  test(`${GENOMES_PER_GRAMMAR} random genomes: the same program (AST and compiled) by tokens as by text`, () => {
    const joiner = createTerminalTokens(grammar.terminals);
    const random = createRandom(name.length * 7 + 1);
    let direct = 0;
    let valid = 0;
    for (let i = 0; i < GENOMES_PER_GRAMMAR; i += 1) {
      const genome = Array.from({ length: 5 + random.int(120) }, () => random.int(256));
      const mapped = mapGenome(grammar, genome, { maxWraps: 10, withTerminals: true });
      if (!mapped.valid) continue;
      valid += 1;
      expect(mapped.terminals.map((t) => grammar.terminals[t]).join('')).toBe(mapped.phenotype);
      const tokens = joiner.tokensOf(mapped.terminals);
      if (tokens === null) continue;
      direct += 1;
      const byText = programOf(() => lang.parse(mapped.phenotype));
      const byTokens = programOf(() => lang.parseTokens(tokens));
      expect(Boolean(byTokens.error)).toBe(Boolean(byText.error));
      if (byText.error) continue;
      expect(withoutLoc(byTokens.program)).toBe(withoutLoc(byText.program));
      expect(compiledView(byTokens.program)).toBe(compiledView(byText.program));
    }
    expect(valid).toBeGreaterThan(GENOMES_PER_GRAMMAR / 4);
    // No shipped grammar needs the text path (all-blocks builds words such as colour-ahead-cyan? from pieces).
    expect(direct).toBe(valid);
  });
});

describe('terminals that meet without a clean cut', () => {
  const cases = [
    ['two words meeting', "<a> ::= forward left<b>\n<b> ::= right", 'forward leftright'],
    ["'-' after ']' (the infix minus, not a negative number)", "<a> ::= repeat 2 [ forward ]<n>\n<n> ::= -1", 'repeat 2 [ forward ]-1'],
    ['an operator pair split over two terminals', "<a> ::= 'if distance <'<b>\n<b> ::= '= 5 [ left ]'", 'if distance <= 5 [ left ]'],
    ['a word built from three pieces', "<a> ::= 'if colour-ahead-'<c>'? [ left ]'\n<c> ::= red", 'if colour-ahead-red? [ left ]'],
  ];
  test.each(cases)('%s: tokenized as one run, as the text is', (what, bnf, text) => {
    const grammar = parseGrammar(bnf);
    const mapped = mapGenome(grammar, [0, 0, 0], { withTerminals: true });
    expect(mapped.phenotype).toBe(text);
    const tokens = createTerminalTokens(grammar.terminals).tokensOf(mapped.terminals);
    const strip = (list) => list.map(({ type, text: t, value, word }) => ({ type, t, value, word }));
    expect(strip(tokens)).toEqual(strip(tokenize(text)));
  });

  test('a comment that could run on into the next terminal is left to the text', () => {
    const grammar = parseGrammar("<a> ::= 'forward ;'<b>\n<b> ::= left");
    const mapped = mapGenome(grammar, [0], { withTerminals: true });
    expect(createTerminalTokens(grammar.terminals).tokensOf(mapped.terminals)).toBeNull();
  });

  test('the fitness scores the same by either path', () => {
    const spec = { kind: 'maze', arenas: ['maze1'], steps: 50 };
    const plain = createFitness(spec);
    for (const bnf of ["<a> ::= forward <b>\n<b> ::= right<c> | left\n<c> ::= left", "<a> ::= 'forward ;' <b>\n<b> ::= right | left"]) {
      const grammar = parseGrammar(bnf);
      const evaluate = createFitness(spec, { terminals: grammar.terminals });
      for (const genome of [[0], [1]]) {
        const mapped = mapGenome(grammar, genome, { withTerminals: true });
        expect(evaluate(mapped.phenotype, { terminals: mapped.terminals })).toEqual(plain(mapped.phenotype));
      }
    }
  });

  test('a program that does not parse keeps the text path\'s message (its real column)', () => {
    const grammar = parseGrammar("<a> ::= forward forward <b>\n<b> ::= colour");
    const mapped = mapGenome(grammar, [0], { withTerminals: true });
    const evaluate = createFitness({ kind: 'maze', arenas: ['maze1'], steps: 50 }, { terminals: grammar.terminals });
    expect(evaluate(mapped.phenotype, { terminals: mapped.terminals })).toEqual(createFitness({ kind: 'maze', arenas: ['maze1'], steps: 50 })(mapped.phenotype));
    expect(evaluate(mapped.phenotype, { terminals: mapped.terminals }).invalid).toMatch(/col 17/);
  });
});
