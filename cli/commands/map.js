'use strict';
// `evobot map --grammar <file|name> [--max-wraps N] [--consume-unit]`: genomes (a JSON array of
// integer arrays on stdin) → a JSON array of phenotypes, null where the mapping is invalid.
const { parseOptions, UsageError } = require('../args');
const { loadGrammar } = require('../../evolver/files-node');
const { mapGenome } = require('../../evolver/mapper');
const { describeJsonError } = require('../../lang/json-problem');

const summary = 'map genomes (JSON on stdin) to phenotypes with a grammar';

const synopsis = 'evobot map --grammar <file|name> [--max-wraps N] [--consume-unit] < genomes.json';
const OPTIONS = {
  grammar: { type: 'string', arg: 'file|name', help: 'a BNF file or a shipped grammar (grammars/*.bnf)' },
  'max-wraps': { type: 'integer', default: 0, min: 0, max: 1000, help: 'times the genome may be reused from its start' },
  'consume-unit': { type: 'boolean', default: false, help: 'read a codon for rules with one alternative too' },
  json: { type: 'boolean', default: true, help: 'the output is always JSON' },
};

function parseGenomes(text) {
  let genomes;
  try {
    genomes = JSON.parse(text);
  } catch (err) {
    throw new UsageError(`stdin: expected a JSON array of genomes (arrays of whole numbers); it is ${describeJsonError(text, err).text}`);
  }
  if (!Array.isArray(genomes)) throw new UsageError('stdin: expected a JSON array of genomes, e.g. [[3, 14, 15], [9, 2]]');
  genomes.forEach((g, i) => {
    if (!Array.isArray(g)) throw new UsageError(`stdin: genome [${i}] must be an array of whole numbers, got ${JSON.stringify(g)}`);
    g.forEach((c, k) => {
      if (!Number.isInteger(c) || c < 0) throw new UsageError(`stdin: genome [${i}] codon [${k}] must be a whole number >= 0, got ${JSON.stringify(c)}`);
    });
  });
  return genomes;
}

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.grammar) throw new UsageError('--grammar <file|name> is required');
  const grammar = loadGrammar(options.grammar);
  const genomes = parseGenomes(await io.readStdin());
  const mapping = { maxWraps: options['max-wraps'], consumeUnit: options['consume-unit'] };
  io.stdout(JSON.stringify(genomes.map((g) => mapGenome(grammar, g, mapping).phenotype)) + '\n');
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
