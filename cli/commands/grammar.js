'use strict';
// `evobot grammar check <file|name> [--json]`: unreachable rules, rules that cannot terminate,
// undefined names, the behaviour-language primitives the grammar's terminals use, and (from a
// sample of derivations) words the language does not know; it fails when no derivation parses.
const { parseArgs, UsageError } = require('../args');
const { analyseGrammarFile } = require('../../evolver/files-node');
const { primitivesUsed } = require('../../evolver/grammar-primitives');
const { sampleGrammar, sampleProblems } = require('../../evolver/grammar-sample');
const { grammarArg } = require('../inputs');

const summary = 'check a grammar: unreachable and non-terminating rules, primitives used';

const synopsis = 'evobot grammar check <file|name> [--samples N] [--json]';
const OPTIONS = {
  samples: { type: 'integer', default: 200, min: 1, max: 100000, help: 'derivations to sample and parse' },
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
};

function report({ source, grammar, problems: structural }, samples) {
  // Only a grammar whose rules all terminate can be sampled; sampling finds words the language rejects.
  const usable = !structural.some((p) => p.severity === 'error');
  const sample = usable ? sampleGrammar(grammar, { samples }) : null;
  const problems = sample ? [...structural, ...sampleProblems(grammar, sample)] : structural;
  return {
    grammar: source,
    start: grammar.rules[0].name,
    rules: grammar.rules.length,
    ok: !problems.some((p) => p.severity === 'error'),
    errors: problems.filter((p) => p.severity === 'error'),
    warnings: problems.filter((p) => p.severity === 'warning'),
    unreachable: problems.filter((p) => /unreachable/.test(p.message)).map((p) => p.message.match(/<([^>]+)>/)[1]),
    nonTerminating: grammar.rules.filter((r) => r.alts.length && r.minDepth === Infinity).map((r) => r.name),
    primitives: primitivesUsed(grammar),
    unknownWords: sample ? sample.unknownWords : [],
    sample: sample && { derivations: sample.samples, distinct: sample.distinct, valid: sample.parsed },
  };
}

function printText(r, io) {
  io.stdout(`${r.grammar}: ${r.rules} rules, start <${r.start}>\n`);
  for (const p of [...r.errors, ...r.warnings]) io.stdout(`  ${p.severity} line ${p.line}, col ${p.col}: ${p.message}\n`);
  io.stdout(`  primitives: ${r.primitives.join(' ') || '(none)'}\n`);
  if (r.sample) io.stdout(`  sampled ${r.sample.derivations} derivations: ${r.sample.distinct} distinct, ${r.sample.valid} valid behaviour programs\n`);
  io.stdout(r.ok ? '  ok\n' : '  the grammar cannot be used until the errors are fixed\n');
}

async function run(argv, io) {
  const { options, positional } = parseArgs(argv, OPTIONS);
  const [sub, file, ...extra] = positional;
  if (sub !== 'check') throw new UsageError(`expected 'grammar check <file>', got '${positional.join(' ')}'`);
  if (!file) throw new UsageError('grammar check needs a grammar file or shipped name');
  if (extra.length) throw new UsageError(`unexpected argument '${extra[0]}'`);
  const r = report(analyseGrammarFile(grammarArg(file, 'grammar check')), options.samples);
  if (options.json) io.stdout(JSON.stringify(r) + '\n');
  else printText(r, io);
  return r.ok ? 0 : 1;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
