'use strict';
// BNF grammars: generated rule sets (quotes, comments, GE_RANGE, '<' runs, unit chains, doubling
// rules), mutated; what reads must map genomes within the mapper's bounds.
const { parseGrammar } = require('../../evolver/grammar');
const { mapGenome } = require('../../evolver/mapper');
const { mutateText, isUserFacing } = require('../mutate');

const PIECES = ['forward', 'left', 'right 90', "'['", "']'", '"|"', 'ifelse (obstacle-ahead?) [', '] [', ']', 'GE_RANGE:4', 'GE_RANGE:0', '# note', '\\n', '<', '<<', "'<x'"];

function generate(random) {
  const rules = 1 + random.int(random.chance(0.02) ? 200 : 6);
  const lines = [];
  for (let r = 0; r < rules; r++) {
    const alts = Array.from({ length: 1 + random.int(4) }, () => Array.from({ length: 1 + random.int(3) }, () => (random.chance(0.5)
      ? `<r${random.int(random.chance(0.05) ? rules + 1 : rules)}>` : random.pick(PIECES))).join(' '));
    lines.push(`<r${r}> ::= ${alts.join(random.chance(0.8) ? ' | ' : '\n  | ')}`);
  }
  if (random.chance(0.02)) lines.push(...Array.from({ length: 30 }, (_, i) => `<d${i}> ::= <d${i + 1}><d${i + 1}>`), '<d30> ::= forward');
  return random.chance(0.3) ? mutateText(lines.join('\n'), random) : lines.join('\n');
}

module.exports = {
  name: 'grammar',
  ciCount: 300, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'evolver/grammar parseGrammar (BNF) and mapGenome of random genomes',
  generate: (random) => ({ text: generate(random), genomes: Array.from({ length: 3 }, () => Array.from({ length: 1 + random.int(40) }, () => random.int(256))) }),
  run({ text, genomes }) {
    let grammar;
    try {
      grammar = parseGrammar(text, { source: 'fuzz.bnf' });
    } catch (err) {
      if (isUserFacing(err)) return 'rejected';
      throw err;
    }
    for (const genome of genomes) mapGenome(grammar, genome, { maxWraps: 2 });
    return 'accepted';
  },
};
