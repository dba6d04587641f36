'use strict';
// Fitness functions over the simulator: a phenotype (behaviour-language text) is parsed,
// compiled once and run on every (arena, start pose, episode seed) episode; the score is the
// mean. Built from a plain, cloneable spec so a worker thread or a Web Worker can build the same
// function.
const lang = require('../lang');
const { createEvaluator } = require('../sim/episode');
const { runRobots, MAX_ROBOTS } = require('../sim/arena-robots');
const { getArena } = require('../sim/arenas');
const { MAX_STEPS, ARENA } = require('../sim/limits');
const { codelength } = require('../sim/metrics');
const { makeProfile } = require('../sim/profile');
const { profileProblem } = require('../sim/profile-check');
const { visitsKey } = require('./top');
const { createTerminalTokens } = require('./terminal-tokens');
const { SettingsError } = require('./errors');

const KINDS = ['maze', 'codelength', 'food', 'custom'];

// Each built-in score reads one episode result of sim/episode.js.
const SCORES = {
  maze: (r) => r.fitness.maze, // eq. 4.2
  food: (r) => r.foodEaten, // Santa Fe: food eaten within the step budget
  codelength: (r, spec) => (spec.codelengthForm === 'listing' && spec.codelengthBonus === 0
    ? r.fitness.codelength
    : codelength(r.visits.counts, { omega: spec.omega, form: spec.codelengthForm, bonus: spec.codelengthBonus })),
};

/**
 * Fills defaults and checks a fitness spec:
 * {kind, arenas: [name | arena object], steps, omega, codelengthForm: 'listing'|'eq5.1',
 *  codelengthBonus, starts (1 to 1000: each arena's first that many start poses, one episode
 *  from each), seeds (episodes per start pose, for noisy profiles), episodeSeed, profile
 *  (overrides of sim/profile.js), module (custom: a path the worker glue can load), options,
 *  team (1 to 8: that many copies of the program share each arena, sim/arena-robots.js; the
 *  score is the mean of theirs, so a child is scored for how its copies do together)}
 */
function resolveFitnessSpec(input) {
  const spec = {
    kind: 'maze', arenas: ['maze1'], steps: 300, omega: 1, codelengthForm: 'listing', codelengthBonus: 0,
    starts: 1, seeds: 1, episodeSeed: 0, profile: {}, module: null, options: {}, team: 1, ...input,
  };
  if (!Number.isInteger(spec.team) || spec.team < 1 || spec.team > MAX_ROBOTS) throw new SettingsError('team', `must be a whole number in [1, ${MAX_ROBOTS}], got ${JSON.stringify(spec.team)}`);
  if (!KINDS.includes(spec.kind)) throw new SettingsError('fitness', `must be one of ${KINDS.join(', ')}, got ${JSON.stringify(spec.kind)}`);
  if (!Array.isArray(spec.arenas) || spec.arenas.length === 0) throw new SettingsError('arenas', 'must list at least one arena');
  if (!Number.isInteger(spec.steps) || spec.steps < 1 || spec.steps > MAX_STEPS) throw new SettingsError('steps', `must be a whole number in [1, ${MAX_STEPS}], got ${JSON.stringify(spec.steps)}`);
  if (!(typeof spec.omega === 'number' && spec.omega > 0 && Number.isFinite(spec.omega))) throw new SettingsError('omega', `must be a positive number, got ${JSON.stringify(spec.omega)}`);
  if (!Number.isInteger(spec.starts) || spec.starts < 1 || spec.starts > ARENA.maxStarts) throw new SettingsError('starts', `must be a whole number in [1, ${ARENA.maxStarts}], got ${JSON.stringify(spec.starts)}`);
  for (const [i, given] of spec.arenas.entries()) {
    const isArena = given !== null && typeof given === 'object' && !Array.isArray(given);
    if (typeof given !== 'string' && !isArena) throw new SettingsError('arenas', `entry ${i + 1} must be an arena name or an arena, got ${JSON.stringify(given)}`);
    const { name, start } = typeof given === 'string' ? getArena(given) : given;
    if (Array.isArray(start) && start.length < spec.starts) throw new SettingsError('starts', `is ${spec.starts}, but arena '${name}' has ${start.length} start pose${start.length === 1 ? '' : 's'}`);
  }
  if (!Number.isInteger(spec.seeds) || spec.seeds < 1 || spec.seeds > 1000) throw new SettingsError('seeds', `must be a whole number in [1, 1000], got ${JSON.stringify(spec.seeds)}`);
  if (!['listing', 'eq5.1'].includes(spec.codelengthForm)) throw new SettingsError('codelengthForm', `must be 'listing' or 'eq5.1', got ${JSON.stringify(spec.codelengthForm)}`);
  const profileIssue = profileProblem(spec.profile);
  if (profileIssue) throw new SettingsError(`profile${profileIssue.path ? `.${profileIssue.path}` : ''}`, `must be ${profileIssue.expected}, got ${JSON.stringify(profileIssue.value)}`);
  if (spec.kind === 'custom' && !spec.module && typeof spec.score !== 'function') {
    throw new SettingsError('fitness', "'custom' needs a module (a file exporting score(result, context)) or a score function");
  }
  return spec;
}

/**
 * Phenotype → program: from the job's terminals when the grammar's terminal table was given
 * (the tokenizer's work done once per terminal, not per program), else by parsing the text.
 * Both give the same program (tests/evolver/terminal-tokens.test.js); a phenotype that does not
 * parse is re-read as text, so its error names its real line and column.
 */
function createProgramReader(terminals) {
  const joiner = terminals ? createTerminalTokens(terminals) : null;
  return function read(phenotype, job) {
    const tokens = joiner && job.terminals ? joiner.tokensOf(job.terminals) : null;
    if (tokens) {
      try {
        return lang.parseTokens(tokens, { source: 'phenotype' });
      } catch (err) {
        if (!(err && err.userFacing)) throw err;
      }
    }
    return lang.parse(phenotype, { source: 'phenotype' });
  };
}

/**
 * @param {Object} spec resolved or partial fitness spec
 * @param {{loadModule?: function(string): Object, terminals?: string[]}} glue loadModule loads a
 *   custom fitness module (Node: require); terminals: the grammar's terminal table, for jobs
 *   that carry their derivation's terminals
 * @returns {function(string, {seed?, terminals?}): {fitness, key, visits} | {invalid: string}}
 *   visits: the first episode's grid; with a built-in score it is the evaluator's own counts
 *   (read or copy them before the next call), a custom score's results keep copies
 */
function createFitness(input, { loadModule, terminals } = {}) {
  const spec = resolveFitnessSpec(input);
  const profile = makeProfile(spec.profile);
  const custom = spec.kind === 'custom';
  const score = custom ? customScore(spec, loadModule) : SCORES[spec.kind];
  const arenas = spec.arenas.map((given) => ({ given, arena: typeof given === 'string' ? getArena(given) : given }));
  // Episode seed n starts at start[n mod count] (docs/arena-format.md): pose first + i, noise
  // round k is seed first + i + k·count, so every round keeps its pose.
  const episodesFrom = (first) => arenas.flatMap(({ given, arena }) => {
    const list = [];
    for (let i = 0; i < spec.starts; i++) {
      for (let k = 0; k < spec.seeds; k++) {
        const seed = spec.episodeSeed + first + i + k * arena.start.length;
        const run = spec.team === 1
          ? createEvaluator({ arena: given, profile, steps: spec.steps, seed, omega: spec.omega, ownVisits: !custom })
          : createTeamEvaluator(arena, profile, spec, seed);
        list.push({ arena: given, seed, run });
      }
    }
    return list;
  });
  const byFirstStart = new Map([[0, episodesFrom(0)]]);
  // A job's `start` (explore varying the start pose) moves every episode on by that many poses.
  const episodesOf = (job) => {
    const first = Number.isInteger(job.start) && job.start > 0 ? job.start : 0;
    if (!byFirstStart.has(first)) byFirstStart.set(first, episodesFrom(first));
    return byFirstStart.get(first);
  };
  const read = createProgramReader(terminals);
  return function evaluate(phenotype, job = {}) {
    let compiled;
    let program;
    try {
      program = read(phenotype, job);
      compiled = lang.compile(program);
    } catch (err) {
      if (err && err.userFacing) return { invalid: err.message };
      throw err;
    }
    const episodes = episodesOf(job);
    let sum = 0;
    let key = '';
    let first = null;
    for (const episode of episodes) {
      // Only a custom score reads the context; the built-in ones take the result alone.
      const context = custom ? { arena: episode.arena, seed: episode.seed, phenotype, program, job } : null;
      const result = episode.run(compiled);
      if (!first) first = result;
      key = first === result ? visitsKey(result.visits) : `${key}|${visitsKey(result.visits)}`;
      sum += result.robots ? teamScore(result, score, spec, context) : score(result, spec, context);
    }
    // The same behaviour is the same visit grids in every episode; the report's grid is the first's.
    return { fitness: sum / episodes.length, key, visits: first.visits };
  };
}

/**
 * Where a team of `team` copies starts in an episode of `seed`: the arena's start poses from the
 * seed's on. The app replays and opens an evolved team on the same poses (app/renderer/evolve/).
 */
function teamStarts(arena, team, seed) {
  if (arena.kind !== 'continuous') throw new SettingsError('team', `a team runs in continuous arenas; '${arena.name}' is a grid arena`);
  if (arena.start.length < team) throw new SettingsError('team', `a team of ${team} needs ${team} start poses; arena '${arena.name}' has ${arena.start.length}`);
  return Array.from({ length: team }, (_, i) => arena.start[(seed + i) % arena.start.length]);
}

/**
 * A team episode: `spec.team` copies of the program, starting on the arena's first start poses
 * from the episode seed's on (the same poses a one-robot run of those seeds would use).
 */
function createTeamEvaluator(arenaIn, profile, spec, seed) {
  const arena = typeof arenaIn === 'string' ? getArena(arenaIn) : arenaIn;
  const starts = teamStarts(arena, spec.team, seed);
  return (compiled) => runRobots({
    arena, profile, steps: spec.steps, seed, omega: spec.omega, robots: starts.map((start) => ({ program: compiled, start })),
  });
}

/** The team's score: the mean of its robots' scores. */
function teamScore(result, score, spec, context) {
  let sum = 0;
  for (const robot of result.robots) sum += score(robot, spec, context);
  return sum / result.robots.length;
}

function customScore(spec, loadModule) {
  if (typeof spec.score === 'function') return (r, s, ctx) => spec.score(r, { ...ctx, options: s.options });
  if (!loadModule) throw new SettingsError('fitness', 'a custom fitness module cannot be loaded here');
  const mod = loadCustomModule(spec.module, loadModule);
  const fn = typeof mod === 'function' ? mod : mod && mod.score;
  if (typeof fn !== 'function') throw new SettingsError('fitness', `${spec.module} must export score(result, context) or be that function`);
  return (r, s, ctx) => {
    let value;
    try {
      value = fn(r, { ...ctx, options: s.options });
    } catch (err) {
      throw moduleError(spec.module, `its score() failed on the program '${clip(ctx.phenotype)}': ${errorLine(err)}`);
    }
    if (typeof value !== 'number' || Number.isNaN(value)) {
      throw moduleError(spec.module, `its score() must return a number, got ${clip(String(value))} for the program '${clip(ctx.phenotype)}'`);
    }
    return value;
  };
}

// A custom module is the user's code: whatever goes wrong in it is reported as theirs, in one line.
function moduleError(file, why) {
  const err = new Error(`fitness module '${file}': ${why}`);
  err.userFacing = true;
  return err;
}

const clip = (text) => (text.length > 60 ? `${text.slice(0, 60)}…` : text).replace(/\s+/g, ' ');

/** `Name: message` and, for a syntax error, where in the module (the first line of V8's stack names it). */
function errorLine(err) {
  // By name, not instanceof: a module loaded in another realm (a test runner's) throws its own Error.
  if (!err || typeof err.message !== 'string') return `it threw ${clip(String(err))}`;
  const where = err.name === 'SyntaxError' && /^(\S+:\d+)\n/.exec(err.stack || '');
  return `${err.name}: ${err.message.split('\n')[0]}${where ? ` (${where[1]})` : ''}`;
}

function loadCustomModule(file, loadModule) {
  try {
    return loadModule(file);
  } catch (err) {
    if (err && err.code === 'MODULE_NOT_FOUND' && String(err.message).includes(file)) throw moduleError(file, 'cannot load it: no such file');
    throw moduleError(file, `cannot load it: ${errorLine(err)}`);
  }
}

module.exports = { createFitness, resolveFitnessSpec, teamStarts, KINDS };
