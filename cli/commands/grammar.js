'use strict';
// `evobot grammar check <file|name> [--json]`: unreachable rules, rules that cannot terminate,
// undefined names, and the behaviour-language primitives the grammar's terminals use.
const { parseArgs, UsageError } = require('../args');
const { analyseGrammarFile } = require('../../evolver/files-node');
const { primitivesUsed } = require('../../evolver/grammar-primitives');

const summary = 'check a grammar: unreachable and non-terminating rules, primitives used';

function report({ source, grammar, problems }) {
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
  };
}

function printText(r, io) {
  io.stdout(`${r.grammar}: ${r.rules} rules, start <${r.start}>\n`);
  for (const p of [...r.errors, ...r.warnings]) io.stdout(`  ${p.severity} line ${p.line}, col ${p.col}: ${p.message}\n`);
  io.stdout(`  primitives: ${r.primitives.join(' ') || '(none)'}\n`);
  io.stdout(r.ok ? '  ok\n' : '  the grammar cannot be used until the errors are fixed\n');
}

async function run(argv, io) {
  const { options, positional } = parseArgs(argv, { json: { type: 'boolean', default: false } });
  const [sub, file, ...extra] = positional;
  if (sub !== 'check') throw new UsageError(`expected 'grammar check <file>', got '${positional.join(' ')}'`);
  if (!file) throw new UsageError('grammar check needs a grammar file or shipped name');
  if (extra.length) throw new UsageError(`unexpected argument '${extra[0]}'`);
  const r = report(analyseGrammarFile(file));
  if (options.json) io.stdout(JSON.stringify(r) + '\n');
  else printText(r, io);
  return r.ok ? 0 : 1;
}

module.exports = { summary, run };
