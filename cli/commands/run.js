'use strict';
// `evobot run --arena <name|file> --program <file|-> [--steps 300] [--seed N] [--omega 1] [--json] [--png out.png]`
// Runs one episode and prints the result (the CLI contract), or a readable summary.
const fs = require('fs');
const { parseArgs, UsageError } = require('../args');
const { arenaArg, programArg } = require('../inputs');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { MAX_STEPS } = require('../../sim/limits');
const { makeProfile } = require('../../sim/profile');

const summary = 'run a behaviour program in an arena (counters, fitness, visits, path)';

function userError(message) {
  const err = new Error(message);
  err.userFacing = true;
  return err;
}

function describe(result, arena) {
  const lines = [
    `arena      ${arena.title} (${arena.name})`,
    `steps      ${result.steps}`,
    `goal       ${arena.goal || arena.kind === 'grid' ? (result.goalReached ? 'reached' : 'not reached') : '(none in this arena)'}`,
    `moves      ${result.moves}`,
    `turns      ${result.turns}`,
    `obstacles  ${result.obstaclesDetected} steps with an obstacle detected`,
    `bumps      ${result.bumps}`,
  ];
  if (arena.kind === 'grid') lines.push(`food eaten ${result.foodEaten}`);
  const visited = result.visits.counts.filter((c) => c > 0).length;
  lines.push(`cells      ${visited} of ${result.visits.counts.length} visited`);
  lines.push(`fitness    maze ${result.fitness.maze}, codelength ${result.fitness.codelength.toFixed(2)} (omega ${result.fitness.omega})`);
  return lines.join('\n') + '\n';
}

const synopsis = 'evobot run --arena <name|file> --program <file|-> [options]';
const OPTIONS = {
  arena: { type: 'string', arg: 'name|file', help: "a built-in arena ('evobot arenas') or an arena JSON file" },
  program: { type: 'string', arg: 'file|-', help: "the behaviour program ('-': read it from stdin)" },
  steps: { type: 'integer', default: 300, min: 0, max: MAX_STEPS, help: 'how many steps the episode lasts' },
  seed: { type: 'integer', default: 0, help: 'picks the start pose and the random numbers' },
  omega: { type: 'number', default: 1, help: 'the codelength fitness weight' },
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
  png: { type: 'string', arg: 'file.png', help: 'also draw the arena, trail and heatmap to a PNG' },
};

async function run(argv, io) {
  const { options, positional } = parseArgs(argv, OPTIONS);
  if (positional.length > 0) throw new UsageError(`unexpected argument '${positional[0]}'`);
  if (!options.arena) throw new UsageError('--arena <name|file> is required (see `evobot arenas`)');
  if (!options.program) throw new UsageError('--program <file|-> is required');
  if (!(options.omega > 0)) throw new UsageError(`--omega must be greater than 0, got ${options.omega}`);

  const arena = arenaArg(options.arena);
  const source = await programArg(options.program, io);
  const program = lang.parse(source.text, { source: source.name });
  const profile = makeProfile();
  const result = runEpisode({ program, arena, profile, steps: options.steps, seed: options.seed, omega: options.omega });

  if (options.png) {
    const { renderPng } = require('../../sim/draw/png-node');
    try {
      fs.writeFileSync(options.png, renderPng({ arena, result, profile }));
    } catch (err) {
      throw userError(`cannot write PNG '${options.png}': ${err.message}`);
    }
  }
  io.stdout(options.json ? JSON.stringify(result) + '\n' : describe(result, arena));
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
