'use strict';
// `evolve(settings, {onProgress, signal})`: the evolver as the CLI and the app use it —
// grammar + fitness spec + GA settings in, the CLI contract's result out. No Node built-ins:
// the caller hands in `makePool` (worker_threads in Node, Web Workers in the browser).
const { parseGrammar } = require('./grammar');
const { resolveSettings } = require('./settings');
const { resolveFitnessSpec, createFitness } = require('./fitness');
const { runSearch } = require('./ga');
const { reverseMap } = require('./reverse');
const { createPool } = require('./pool');
const { createRandom, deriveSeed } = require('./random');
const { SettingsError } = require('./errors');

const OWN_KEYS = ['grammar', 'fitness', 'workers', 'startPrograms'];

function resolveGrammar(grammar) {
  if (typeof grammar === 'string') return parseGrammar(grammar, { source: 'grammar' });
  if (grammar && Array.isArray(grammar.rules) && Array.isArray(grammar.terminals)) return grammar;
  throw new SettingsError('grammar', 'must be BNF text or a grammar from parseGrammar/grammarFromObject');
}

function resolveWorkers(workers) {
  const n = workers === undefined ? 0 : workers;
  if (!Number.isInteger(n) || n < 0 || n > 256) throw new SettingsError('workers', `must be a whole number in [0, 256], got ${JSON.stringify(workers)}`);
  return n;
}

/**
 * Adds the visit grids to gallery entries, replayed on this thread (visits depend only on the
 * program, so the first arena's episode under any score gives them: from the first start pose,
 * or from the entry's own `start` when explore varied it).
 * @param {Object<string, Object[]>} galleries e.g. {top, bottom}
 * @param {boolean} wanted false (the hooks' visits: false) leaves the galleries as they are
 */
function withVisits(galleries, spec, wanted = true) {
  const entries = Object.values(galleries).flat();
  if (!wanted || entries.length === 0) return galleries;
  const replay = createFitness({ ...spec, kind: 'maze', module: null, score: undefined, starts: 1, seeds: 1 });
  const grids = new Map();
  const id = (e) => `${e.start || 0} ${e.phenotype}`;
  for (const e of entries) {
    if (grids.has(id(e))) continue;
    const { width, height, counts } = replay(e.phenotype, { start: e.start }).visits;
    grids.set(id(e), { width, height, counts: Array.from(counts) }); // plain array: survives JSON
  }
  return Object.fromEntries(Object.entries(galleries).map(([name, list]) => [name, list.map((e) => ({ ...e, visits: grids.get(id(e)) }))]));
}

/** Genomes for the programs to start from (e.g. the child's own), so they join the first population. */
function startGenomes(grammar, programs, s) {
  const random = createRandom(deriveSeed(s.seed, 0x5eed));
  return (programs || []).map((text, i) => {
    try {
      return reverseMap(grammar, text, { ...s, random, ignoreParens: true });
    } catch (err) {
      throw new SettingsError(`startPrograms[${i}]`, `cannot be used: ${err.reason || err.message}`);
    }
  });
}

/**
 * @param {Object} settings {grammar, fitness: spec or kind, workers, startPrograms, ...GA settings}
 * @param {{onProgress?, signal?, makePool?: function({workers, fitness, terminals}): Promise<pool>, visits?: boolean}} hooks
 *   visits: false leaves the galleries without their visit grids, for a caller that draws none
 *   (the CLI without --out): replaying them costs a cold process a tenth of a small job
 */
async function evolve(settings, { onProgress, signal, makePool = createPool, visits = true } = {}) {
  const grammar = resolveGrammar(settings.grammar);
  const s = resolveSettings(settings, OWN_KEYS);
  const spec = resolveFitnessSpec(typeof settings.fitness === 'string' ? { kind: settings.fitness } : settings.fitness || {});
  const workers = resolveWorkers(settings.workers);
  const seedGenomes = startGenomes(grammar, settings.startPrograms, s);
  const pool = await makePool({ workers, fitness: spec, terminals: grammar.terminals });
  let result;
  try {
    result = await runSearch(grammar, s, { evaluate: (jobs) => pool.evaluate(jobs), onProgress, signal, seedGenomes });
  } finally {
    await pool.close();
  }
  return { ...result, ...withVisits({ top: result.top, bottom: result.bottom }, spec, visits) };
}

module.exports = { evolve, resolveGrammar, resolveWorkers, withVisits };
