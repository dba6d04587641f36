'use strict';
// `evobot evolve (--grammar <file|name> | --toolbox beginner|expert) --arena <name|file>[,...] --fitness maze|codelength|food|custom
//  [GA options] [--json] [--out dir]`: Grammatical Evolution of behaviour programs.
// Without --json: a live progress line on stderr, then the best program in readable form.
// Ctrl-C stops after the current generation and still reports what was found.
const fs = require('fs');
const { parseOptions, UsageError } = require('../args');
const { arenaArg, grammarArg, programArg } = require('../inputs');
const { evolve } = require('../../evolver/evolve');
const { createNodePool } = require('../../evolver/pool-node');
const { loadGrammar, readable, prepareOutDir, writeResults } = require('../../evolver/files-node');
const { SHARED_OPTIONS, withHelp } = require('../evolver-options');
const { settingsFrom, fitnessFrom, runInterruptible, startsNote } = require('../../evolver/cli-options');
const { LEVELS } = require('../../blocks/levels');
const { historyCsv } = require('../../evolver/results-csv');

const summary = 'evolve a behaviour program with Grammatical Evolution';
const synopsis = 'evobot evolve (--grammar <file|name> | --toolbox beginner|expert) --arena <name|file>[,...] --fitness maze|codelength|food|custom [options]';

const OPTIONS = {
  ...SHARED_OPTIONS,
  ...withHelp({
    runs: { type: 'number' },
    generations: { type: 'number' },
    population: { type: 'number' },
    'generation-gap': { type: 'number' },
    crossover: { type: 'number' },
    mutation: { type: 'number' },
    duplication: { type: 'number' },
    pruning: { type: 'number' },
    selection: { type: 'string', choices: ['roulette', 'tournament'], help: 'how parents are picked (default roulette)' },
    'tournament-size': { type: 'number' },
    elitism: { type: 'number' },
  }),
  start: { type: 'string', arg: 'file', help: 'a program to seed the first population with' },
  toolbox: { type: 'string', choices: LEVELS, help: "evolve with the app's grammar of that toolbox level instead of --grammar" },
  csv: { type: 'string', arg: 'file', help: 'also write the history as CSV: one row per run × generation (best, mean, invalid), the settings in columns' },
};

function progressLine(e) {
  const rate = e.elapsed > 0 ? Math.round(e.evaluations / e.elapsed) : 0;
  const fmt = (v) => (v === null ? '–' : Number(v.toFixed(2)));
  return `run ${e.run + 1} gen ${e.generation}: best ${fmt(e.best)} mean ${fmt(e.mean)} invalid ${e.invalid} · ${e.evaluations} evals, ${rate}/s`;
}

function contractView(result) {
  return {
    best: result.best && { phenotype: result.best.phenotype, genome: result.best.genome, fitness: result.best.fitness, run: result.best.run, generation: result.best.generation },
    history: result.history,
    evaluations: result.evaluations,
    seconds: result.seconds,
    top: result.top.map(({ phenotype, fitness }) => ({ phenotype, fitness })),
    runs: result.runs.map(({ run, best }) => ({ run, fitness: best ? best.fitness : null, phenotype: best ? best.phenotype : null })),
    cancelled: result.cancelled,
  };
}

/** Why no program was found: the grammar derives none the language accepts, or the search was too short. */
function nothingValid(grammar, grammarName, evaluations) {
  const { sampleGrammar, sampleProblems } = require('../../evolver/grammar-sample'); // only when a search found nothing
  const found = `no valid program was found in ${evaluations} evaluations with grammar '${grammarName}'`;
  const sample = sampleGrammar(grammar);
  if (sample.parsed > 0) return `${found} (try more generations or a larger population)`;
  const [first] = sampleProblems(grammar, sample).filter((p) => p.severity === 'warning');
  const where = first ? `: ${first.line ? `line ${first.line}, col ${first.col}: ` : ''}${first.message}` : '';
  return `${found}: none of its derivations is a behaviour program${where} (see 'evobot grammar check')`;
}

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (Boolean(options.grammar) === Boolean(options.toolbox)) throw new UsageError(`give one of --grammar <file|name> or --toolbox ${LEVELS.join('|')}`);
  const fitness = fitnessFrom(options, (name) => arenaArg(name), {});
  // The app's "use the blocks in my toolbox" grammar, so a run exported from the app can be redone here;
  // loaded only then, since it brings in every block definition.
  const grammar = options.toolbox ? require('../../blocks/level-grammar').levelGrammar(options.toolbox).grammar : loadGrammar(grammarArg(options.grammar));
  const settings = { ...settingsFrom(options), grammar, fitness };
  if (options.start) settings.startPrograms = [(await programArg(options.start, io)).text];
  if (options.out) prepareOutDir(options.out);
  const runs = settings.runs || 1;
  const onProgress = options.json ? undefined : (e) => {
    if (e.type === 'generation') io.stderr(`\r${progressLine(e)}\x1b[K`);
    else io.stderr(`\rrun ${e.run + 1}/${runs} done: best ${e.best ? e.best.fitness : '–'} (generation ${e.best ? e.best.generation : '–'})\x1b[K\n`);
  };
  const result = await runInterruptible((signal) => evolve(settings, { onProgress, signal, makePool: createNodePool, visits: Boolean(options.out) }));
  if (options.out) {
    writeResults({ dir: options.out, result: { ...contractView(result), top: result.top, bottom: result.bottom, settings: { ...settings, grammar: options.grammar || `${options.toolbox} toolbox`, fitness: { ...fitness, arenas: (options.arena || '').split(',') } } },
      arena: fitness.arenas[0], steps: fitness.steps, omega: fitness.omega, galleries: { top: result.top, least: result.bottom } });
  }
  if (options.csv) {
    fs.writeFileSync(options.csv, historyCsv(result.history, { settings, fitness, grammar: options.grammar || `${options.toolbox} toolbox` }));
  }
  if (options.json) io.stdout(JSON.stringify(contractView(result)) + '\n');
  else io.stderr('\n');
  if (!result.best) {
    io.stderr(`evobot evolve: ${nothingValid(grammar, options.grammar || `the ${options.toolbox} toolbox's grammar`, result.evaluations)}\n`);
    return 1;
  }
  if (options.json) return 0;
  io.stdout(`${result.cancelled ? 'stopped early; ' : ''}best fitness ${result.best.fitness}${startsNote(fitness)} (run ${result.best.run + 1}, generation ${result.best.generation}), ${result.evaluations} evaluations in ${result.seconds.toFixed(1)} s\n`);
  io.stdout(readable(result.best.phenotype).trimEnd() + '\n');
  if (options.out) io.stdout(`results written to ${options.out}\n`);
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run, progressLine };
