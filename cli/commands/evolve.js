'use strict';
// `evobot evolve (--grammar <file|name> | --toolbox beginner|expert) --arena <name|file>[,...] --fitness maze|codelength|food|custom
//  [GA options] [--json] [--out dir]`: Grammatical Evolution of behaviour programs.
// Without --json: a live progress line on stderr, then the best program in readable form.
// Ctrl-C stops after the current generation and still reports what was found.
const fs = require('fs');
const { parseArgs, UsageError } = require('../args');
const { evolve } = require('../../evolver/evolve');
const { createNodePool } = require('../../evolver/pool-node');
const { loadGrammar, loadArena, readable, writeResults } = require('../../evolver/files-node');
const { MAPPING_OPTIONS, FITNESS_OPTIONS, settingsFrom, fitnessFrom, runInterruptible } = require('../../evolver/cli-options');
const { LEVELS } = require('../../blocks/toolbox');
// The app's "use the blocks in my toolbox" grammar, so a run exported from the app can be redone here.
const { levelGrammar } = require('../../blocks/level-grammar');

const summary = 'evolve a behaviour program with Grammatical Evolution';

const OPTIONS = {
  ...MAPPING_OPTIONS,
  ...FITNESS_OPTIONS,
  runs: { type: 'number' },
  generations: { type: 'number' },
  population: { type: 'number' },
  'generation-gap': { type: 'number' },
  crossover: { type: 'number' },
  mutation: { type: 'number' },
  duplication: { type: 'number' },
  pruning: { type: 'number' },
  selection: { type: 'string', choices: ['roulette', 'tournament'] },
  'tournament-size': { type: 'number' },
  elitism: { type: 'number' },
  start: { type: 'string' },
  toolbox: { type: 'string', choices: LEVELS },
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

async function run(argv, io) {
  const { options, positional } = parseArgs(argv, OPTIONS);
  if (positional.length) throw new UsageError(`unexpected argument '${positional[0]}'`);
  if (Boolean(options.grammar) === Boolean(options.toolbox)) throw new UsageError(`give one of --grammar <file|name> or --toolbox ${LEVELS.join('|')}`);
  const fitness = fitnessFrom(options, loadArena, {});
  const grammar = options.toolbox ? levelGrammar(options.toolbox).grammar : loadGrammar(options.grammar);
  const settings = { ...settingsFrom(options), grammar, fitness };
  if (options.start) {
    if (!fs.existsSync(options.start)) throw new UsageError(`--start: no such program file '${options.start}'`);
    settings.startPrograms = [fs.readFileSync(options.start, 'utf8')];
  }
  const runs = settings.runs || 1;
  const onProgress = options.json ? undefined : (e) => {
    if (e.type === 'generation') io.stderr(`\r${progressLine(e)}\x1b[K`);
    else io.stderr(`\rrun ${e.run + 1}/${runs} done: best ${e.best ? e.best.fitness : '–'} (generation ${e.best ? e.best.generation : '–'})\x1b[K\n`);
  };
  const result = await runInterruptible((signal) => evolve(settings, { onProgress, signal, makePool: createNodePool }));
  if (options.out) {
    writeResults({ dir: options.out, result: { ...contractView(result), top: result.top, bottom: result.bottom, settings: { ...settings, grammar: options.grammar || `${options.toolbox} toolbox`, fitness: { ...fitness, arenas: (options.arena || '').split(',') } } },
      arena: fitness.arenas[0], steps: fitness.steps, omega: fitness.omega, galleries: { top: result.top, least: result.bottom } });
  }
  if (options.json) {
    io.stdout(JSON.stringify(contractView(result)) + '\n');
    return 0;
  }
  io.stderr('\n');
  if (!result.best) {
    io.stdout(`no valid program was found in ${result.evaluations} evaluations (try more generations or a larger population)\n`);
    return 1;
  }
  io.stdout(`${result.cancelled ? 'stopped early; ' : ''}best fitness ${result.best.fitness} (run ${result.best.run + 1}, generation ${result.best.generation}), ${result.evaluations} evaluations in ${result.seconds.toFixed(1)} s\n`);
  io.stdout(readable(result.best.phenotype).trimEnd() + '\n');
  if (options.out) io.stdout(`results written to ${options.out}\n`);
  return 0;
}

module.exports = { summary, run, progressLine };
