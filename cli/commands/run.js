'use strict';
// `evobot run --arena <name|file> --program <file|-> [--steps 300] [--seed N] [--omega 1] [--json] [--png out.png]`
// Runs one episode and prints the result (the CLI contract), or a readable summary. With
// `--robots N` (2 to 8), N robots share the arena (sim/arena-robots.js): one --program for all
// or one per robot, --start x,y,heading per robot (else the arena's starts in turn); --json then
// prints {robots: [...], visits} with the one-robot fields for each robot. With `--starts N` the
// program runs once from each of the arena's start poses seed … seed+N−1, as `evolve --starts`
// scores it: each run's counters and the mean fitness (--json: {starts: [...], fitness}).
const fs = require('fs');
const { parseOptions, UsageError } = require('../args');
const { arenaArg, programArg, startsArg } = require('../inputs');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { runRobots, MAX_ROBOTS } = require('../../sim/arena-robots');
const { MAX_STEPS, ARENA } = require('../../sim/limits');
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
  program: { type: 'string', arg: 'file|-', repeat: true, help: "the behaviour program ('-': read it from stdin); with --robots, once for all or once per robot" },
  robots: { type: 'integer', default: 1, min: 1, max: MAX_ROBOTS, help: 'how many robots share the arena' },
  start: { type: 'string', arg: 'x,y,heading', repeat: true, help: "with --robots: a robot's start pose (cm, degrees), once per robot in order" },
  steps: { type: 'integer', default: 300, min: 0, max: MAX_STEPS, help: 'how many steps the episode lasts' },
  seed: { type: 'integer', default: 0, help: 'picks the start pose and the random numbers' },
  starts: { type: 'integer', default: 1, min: 1, max: ARENA.maxStarts, help: "run from this many of the arena's start poses (from --seed's on) and give the mean fitness" },
  omega: { type: 'number', default: 1, help: 'the codelength fitness weight' },
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
  png: { type: 'string', arg: 'file.png', help: 'also draw the arena, trail and heatmap to a PNG' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.arena) throw new UsageError('--arena <name|file> is required (see `evobot arenas`)');
  if (!options.program) throw new UsageError('--program <file|-> is required');
  if (!(options.omega > 0)) throw new UsageError(`--omega must be greater than 0, got ${options.omega}`);

  const arena = arenaArg(options.arena);
  if (options.starts > 1) return runFromStarts(options, arena, io);
  if (options.robots > 1 || options.start) return runSeveral(options, arena, io);
  if (options.program.length > 1) throw new UsageError('--program is given once for one robot (several programs need --robots N)');
  const source = await programArg(options.program[0], io);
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

/** One robot from `--starts N` start poses: each episode, then the mean fitness (what evolve scores). */
async function runFromStarts(options, arena, io) {
  const n = options.starts;
  if (options.robots > 1 || options.start) throw new UsageError('--starts runs one robot; leave out --robots and --start');
  if (options.png) throw new UsageError('--png draws one episode; leave it out with --starts');
  if (options.program.length > 1) throw new UsageError('--program is given once with --starts');
  if (arena.start.length < n) throw new UsageError(`--starts is ${n}, but arena '${arena.name}' has ${arena.start.length} start pose${arena.start.length === 1 ? '' : 's'}`);
  const source = await programArg(options.program[0], io);
  const program = lang.compile(lang.parse(source.text, { source: source.name }));
  const profile = makeProfile();
  const runs = Array.from({ length: n }, (_, i) => runEpisode({ program, arena, profile, steps: options.steps, seed: options.seed + i, omega: options.omega }));
  const mean = (pick) => runs.reduce((sum, r) => sum + pick(r), 0) / n;
  const fitness = { maze: mean((r) => r.fitness.maze), codelength: mean((r) => r.fitness.codelength), omega: options.omega };
  const poseOf = (i) => Math.abs(options.seed + i) % arena.start.length; // as the simulator picks it
  if (options.json) {
    io.stdout(JSON.stringify({ starts: runs.map((r, i) => ({ start: poseOf(i), ...r })), fitness }) + '\n');
    return 0;
  }
  const blocks = runs.map((r, i) => {
    const pose = arena.start[poseOf(i)];
    return `from start pose ${poseOf(i)} (${pose.x},${pose.y},${pose.heading})\n${describe(r, arena).replace(/^(?=.)/gm, '  ')}`;
  });
  io.stdout(`${blocks.join('')}mean over ${n} start poses: fitness maze ${fitness.maze}, codelength ${fitness.codelength.toFixed(2)} (omega ${options.omega})\n`);
  return 0;
}

async function runSeveral(options, arena, io) {
  const n = options.robots;
  if (options.program.length !== 1 && options.program.length !== n) {
    throw new UsageError(`--robots ${n} takes one --program for all robots or ${n} of them, got ${options.program.length}`);
  }
  const starts = startsArg(options.start || [], arena, makeProfile());
  if (starts.length > n) throw new UsageError(`--robots ${n} takes at most ${n} --start poses, got ${starts.length}`);
  if (options.png) throw new UsageError('--png draws one robot; leave it out with --robots');
  const programs = [];
  for (const file of options.program) {
    const source = await programArg(file, io);
    programs.push(lang.parse(source.text, { source: source.name }));
  }
  const robots = Array.from({ length: n }, (_, i) => ({ program: programs[programs.length === 1 ? 0 : i], start: starts[i] }));
  const outcome = runRobots({ arena, profile: makeProfile(), robots, steps: options.steps, seed: options.seed, omega: options.omega });
  io.stdout(options.json ? JSON.stringify(outcome) + '\n' : outcome.robots.map((r) => `${r.name} (${r.colour}), from ${r.start.x},${r.start.y},${r.start.heading}\n${describe(r, arena).replace(/^/gm, '  ')}`).join(''));
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
