'use strict';
// What the evolve panel asks for, in the child's words, turned into the evolver's settings:
// a goal (→ fitness), arenas, a grammar, and the GA parameters under the thesis's names. Every
// bad value becomes a FieldError naming the form field, so the panel can point at it.
const { resolveSettings, resolveFitnessSpec, parseGrammar } = require('../../../evolver');

// Each goal in plain words, with the fitness it means and where it makes sense by default.
const GOALS = {
  reach: { fitness: 'maze', arenas: ['maze1'], grammar: 'toolbox', steps: 1000 },
  interesting: { fitness: 'codelength', arenas: ['colour'], grammar: 'colours-example2', steps: 300 },
  food: { fitness: 'food', arenas: ['santa-fe'], grammar: 'santa-fe', steps: 600 },
};

// "How long to search": one slider, from a quick look to the thesis's own scale.
const DURATIONS = [
  { generations: 5, population: 20 },
  { generations: 10, population: 40 },
  { generations: 20, population: 100 },
  { generations: 30, population: 300 },
  { generations: 50, population: 700 },
];

// The expert view's fields: evolver setting key → form field kind.
const EXPERT_FIELDS = {
  runs: 'integer', generations: 'integer', population: 'integer', generationGap: 'number',
  crossover: 'number', mutation: 'number', codonSize: 'integer', minCodon: 'integer', maxCodon: 'integer',
  maxWraps: 'integer', steps: 'integer', seed: 'integer', workers: 'integer',
};
const MAX_WORKERS = 8;

class FieldError extends Error {
  constructor(field, message) {
    super(message);
    this.name = 'FieldError';
    this.userFacing = true;
    this.field = field;
  }
}

/** The expert values a goal and a slider position start from (what the simple view runs). */
function defaultSettings(goal, duration = 2) {
  const g = GOALS[goal];
  if (!g) throw new FieldError('goal', `unknown goal '${goal}' (expected ${Object.keys(GOALS).join(', ')})`);
  const d = DURATIONS[duration];
  if (!d) throw new FieldError('duration', `must be a slider position 0..${DURATIONS.length - 1}, got ${duration}`);
  return {
    runs: 1, ...d, generationGap: 0.9, crossover: 0.9, mutation: 0.01, codonSize: 8, minCodon: 0, maxCodon: 255,
    maxWraps: 10, steps: g.steps, seed: 0, workers: 0,
  };
}

/** Form text → number, or a FieldError saying what the field needs. */
function readNumber(field, kind, text) {
  const value = typeof text === 'number' ? text : Number(String(text).trim());
  if (String(text).trim() === '' || !Number.isFinite(value) || (kind === 'integer' && !Number.isInteger(value))) {
    throw new FieldError(field, `${field} must be ${kind === 'integer' ? 'a whole number' : 'a number'}, got '${text}'`);
  }
  return value;
}

function asFieldError(field, err) {
  if (err && err.name === 'SettingsError') return new FieldError(err.parameter in EXPERT_FIELDS ? err.parameter : field, err.message);
  if (err && err.userFacing) return new FieldError(field, err.message);
  return err;
}

/**
 * Checks the panel's choices and builds the worker's job.
 * @param {{mode?: 'evolve'|'explore', goal, arenas: string[], grammarText: string, values: Object,
 *   startProgram?: string, samples?: number}} form  values: the expert fields (strings or numbers)
 * @returns {{kind, settings, replay: {arenas, steps, seed, fitness}}}
 */
function buildJob(form) {
  const goal = GOALS[form.goal];
  if (!goal) throw new FieldError('goal', `pick a goal (${Object.keys(GOALS).join(', ')})`);
  if (!Array.isArray(form.arenas) || form.arenas.length === 0) throw new FieldError('arenas', 'pick at least one arena');
  const values = {};
  for (const [field, kind] of Object.entries(EXPERT_FIELDS)) values[field] = readNumber(field, kind, form.values[field]);
  const { steps, workers, ...ga } = values;
  if (workers < 0 || workers > MAX_WORKERS) throw new FieldError('workers', `workers must be a whole number in [0, ${MAX_WORKERS}], got ${workers}`);

  let fitness;
  try {
    fitness = resolveFitnessSpec({ kind: goal.fitness, arenas: form.arenas, steps });
  } catch (err) {
    throw asFieldError('steps', err);
  }
  try {
    parseGrammar(form.grammarText, { source: 'grammar' });
  } catch (err) {
    throw asFieldError('grammar', err);
  }
  const replay = { arenas: form.arenas, steps, seed: fitness.episodeSeed, fitness: goal.fitness };

  if (form.mode === 'explore') {
    const samples = readNumber('samples', 'integer', form.samples);
    if (samples < 1 || samples > 100000) throw new FieldError('samples', `samples must be a whole number in [1, 100000], got ${samples}`);
    const settings = { samples, fitness, workers, seed: ga.seed, maxWraps: ga.maxWraps, codonSize: ga.codonSize, minCodon: ga.minCodon, maxCodon: ga.maxCodon };
    if (form.angleProgram) Object.assign(settings, { program: form.angleProgram, angleRange: [1, 360] });
    else settings.grammar = form.grammarText;
    return { kind: 'explore', settings: checked(settings, ['samples', 'fitness', 'workers', 'grammar', 'program', 'angleRange']), replay };
  }
  const settings = { ...ga, grammar: form.grammarText, fitness, workers };
  if (form.startProgram) settings.startPrograms = [form.startProgram];
  return { kind: 'evolve', settings: checked(settings, ['grammar', 'fitness', 'workers', 'startPrograms']), replay };
}

/** The GA settings as the evolver will check them, so the child hears about a bad one now. */
function checked(settings, ownKeys) {
  try {
    resolveSettings(settings, ownKeys);
  } catch (err) {
    throw asFieldError('settings', err);
  }
  return settings;
}

/** A rough time left in seconds from the generations done so far (null until one is done). */
function timeLeft({ elapsed, run, generation }, { runs, generations }) {
  const done = run * (generations + 1) + generation + 1;
  const total = runs * (generations + 1);
  if (done <= 0 || elapsed <= 0) return null;
  return Math.max(0, (elapsed / done) * (total - done));
}

module.exports = { GOALS, DURATIONS, EXPERT_FIELDS, FieldError, defaultSettings, buildJob, timeLeft };
