'use strict';
// `evobot explore (--grammar <file|name> | --program <file>) [--samples N] [--angle-range lo,hi]
//  [--vary-start] [--starts N] [--arena colour] [--fitness codelength] [--json] [--out dir]`: random
// search ranked by fitness (codelength by default), the thesis's Interesting-Behaviours model.
const fs = require('fs');
const { parseOptions, UsageError } = require('../args');
const { arenaArg, grammarArg, programArg } = require('../inputs');
const { explore } = require('../../evolver/explore');
const { createNodePool } = require('../../evolver/pool-node');
const { loadGrammar, readable, prepareOutDir, writeResults } = require('../../evolver/files-node');
const { SHARED_OPTIONS } = require('../evolver-options');
const { settingsFrom, fitnessFrom, runInterruptible, startsNote } = require('../../evolver/cli-options');
const { exploreCsv } = require('../../evolver/results-csv');

const summary = 'random search for interesting behaviours, ranked by codelength';
const synopsis = 'evobot explore (--grammar <file|name> | --program <file|->) [--samples N] [--angle-range lo,hi] [options]';

const OPTIONS = {
  ...SHARED_OPTIONS,
  program: { type: 'string', arg: 'file|-', help: "vary the angles of this program ('-': read it from stdin)" },
  samples: { type: 'number', default: 1000, help: 'how many programs to try' },
  'angle-range': { type: 'string', arg: 'lo,hi', help: 'with --program: the range angles are drawn from (default 1,360)' },
  'vary-start': { type: 'boolean', default: false, help: "draw each sample's start pose too, from the first arena's start poses" },
  csv: { type: 'string', arg: 'file', help: 'also write the ranked behaviours as CSV (list, rank, score, program), the settings in columns' },
};

function angleRange(text) {
  if (text === undefined) return undefined;
  const m = /^(\d+),(\d+)$/.exec(text);
  if (!m) throw new UsageError(`--angle-range expects lo,hi (e.g. 1,360), got '${text}'`);
  return [Number(m[1]), Number(m[2])];
}

/** A gallery entry as the JSON output gives it: the program, its score and (when varied) its start pose. */
const withoutVisits = ({ phenotype, fitness, start }) => ({ phenotype, fitness, ...(start === undefined ? {} : { start }) });

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (Boolean(options.grammar) === Boolean(options.program)) throw new UsageError('give one of --grammar <file|name> or --program <file|->');
  const fitness = fitnessFrom(options, (name) => arenaArg(name), { kind: 'codelength', arena: 'colour' });
  const settings = { ...settingsFrom(options), samples: options.samples, fitness, angleRange: angleRange(options['angle-range']), varyStart: options['vary-start'] };
  if (options.grammar) settings.grammar = loadGrammar(grammarArg(options.grammar));
  else settings.program = (await programArg(options.program, io)).text;
  if (options.out) prepareOutDir(options.out);
  const onProgress = options.json ? undefined : (e) => io.stderr(`\r${e.done}/${e.samples} programs, ${e.evaluations} distinct, best ${e.best === null ? '–' : e.best.toFixed(1)}\x1b[K`);
  const result = await runInterruptible((signal) => explore(settings, { onProgress, signal, makePool: createNodePool, visits: Boolean(options.out) }));
  const view = {
    samples: result.samples, evaluations: result.evaluations, invalid: result.invalid, seconds: result.seconds, cancelled: result.cancelled,
    top: result.top.map(withoutVisits),
    bottom: result.bottom.map(withoutVisits),
  };
  if (options.out) {
    writeResults({ dir: options.out, result: { ...view, best: result.top[0] || null, top: result.top, bottom: result.bottom },
      arena: fitness.arenas[0], steps: fitness.steps, omega: fitness.omega, galleries: { top: result.top, least: result.bottom } });
  }
  if (options.csv) {
    fs.writeFileSync(options.csv, exploreCsv(result, { settings, fitness, grammar: options.grammar || `angles of ${options.program}` }));
  }
  if (options.json) {
    io.stdout(JSON.stringify(view) + '\n');
    return 0;
  }
  io.stderr('\n');
  io.stdout(`${result.evaluations} distinct programs in ${result.seconds.toFixed(1)} s; the most interesting${startsNote(fitness)}:\n`);
  result.top.slice(0, 5).forEach((t, i) => io.stdout(`${i + 1}. ${t.fitness.toFixed(1)}${t.start === undefined ? '' : ` (from start pose ${t.start})`}: ${readable(t.phenotype).replace(/\n/g, ' ')}\n`));
  if (options.out) io.stdout(`results written to ${options.out}\n`);
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
