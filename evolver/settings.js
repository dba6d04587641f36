'use strict';
// The GA's parameters: defaults (jGE's, see docs/evolver.md) and validation. Every bad value is
// a SettingsError naming the parameter, its allowed range and what was given.
const { SettingsError } = require('./errors');

const MAX_CODON_LIMIT = 2 ** 31 - 1;

// key → {flag (CLI spelling), kind, lo, hi, default}; `lo`/`hi` inclusive unless `loOpen`.
const PARAMETERS = {
  runs: { flag: 'runs', kind: 'integer', lo: 1, hi: 10000, default: 1 },
  generations: { flag: 'generations', kind: 'integer', lo: 0, hi: 100000, default: 50 },
  population: { flag: 'population', kind: 'integer', lo: 2, hi: 1000000, default: 100 },
  generationGap: { flag: 'generation-gap', kind: 'number', lo: 0, loOpen: true, hi: 1, default: 0.9 },
  crossover: { flag: 'crossover', kind: 'number', lo: 0, hi: 1, default: 0.9 },
  mutation: { flag: 'mutation', kind: 'number', lo: 0, hi: 1, default: 0.01 },
  duplication: { flag: 'duplication', kind: 'number', lo: 0, hi: 1, default: 0.01 },
  pruning: { flag: 'pruning', kind: 'number', lo: 0, hi: 1, default: 0.01 },
  codonSize: { flag: 'codon-size', kind: 'integer', lo: 1, hi: 31, default: 8 },
  minCodon: { flag: 'min-codon', kind: 'integer', lo: 0, hi: MAX_CODON_LIMIT, default: 0 },
  maxCodon: { flag: 'max-codon', kind: 'integer', lo: 1, hi: MAX_CODON_LIMIT }, // default: 2^codonSize − 1
  maxWraps: { flag: 'max-wraps', kind: 'integer', lo: 0, hi: 1000, default: 10 },
  minLength: { flag: 'min-length', kind: 'integer', lo: 1, hi: 100000, default: 15 },
  maxLength: { flag: 'max-length', kind: 'integer', lo: 1, hi: 100000, default: 50 },
  maxGenomeLength: { flag: 'max-genome-length', kind: 'integer', lo: 1, hi: 1000000, default: 5000 },
  maxInitDepth: { flag: 'max-init-depth', kind: 'integer', lo: 1, hi: 100, default: 6 },
  tournamentSize: { flag: 'tournament-size', kind: 'integer', lo: 1, hi: 1000000, default: 2 },
  elitism: { flag: 'elitism', kind: 'integer', lo: 0, hi: 1000000, default: 0 },
  seed: { flag: 'seed', kind: 'integer', lo: 0, hi: 2 ** 53 - 1, default: 0 },
  top: { flag: 'top', kind: 'integer', lo: 0, hi: 10000, default: 20 },
};
const CHOICES = {
  initialisation: { flag: 'init', choices: ['random', 'sensible'], default: 'random' },
  selection: { flag: 'selection', choices: ['roulette', 'tournament'], default: 'roulette' },
};
const FLAGS = { consumeUnit: false, cache: true };

function describeRange(p) {
  const what = p.kind === 'integer' ? 'a whole number' : 'a number';
  return `${what} in ${p.loOpen ? '(' : '['}${p.lo}, ${p.hi}]`;
}

function checkNumber(key, p, value) {
  const ok = typeof value === 'number' && Number.isFinite(value)
    && (p.kind !== 'integer' || Number.isInteger(value))
    && (p.loOpen ? value > p.lo : value >= p.lo) && value <= p.hi;
  if (!ok) throw new SettingsError(key, `must be ${describeRange(p)}, got ${JSON.stringify(value)}`);
}

/**
 * Fills defaults and validates. Unknown keys are refused so a typo is not silently ignored.
 * @param {Object} input GA settings (camelCase keys, see PARAMETERS)
 * @param {string[]} [extraKeys] keys the caller handles itself (fitness, grammar, ...)
 */
function resolveSettings(input = {}, extraKeys = []) {
  const known = new Set([...Object.keys(PARAMETERS), ...Object.keys(CHOICES), ...Object.keys(FLAGS), ...extraKeys]);
  for (const key of Object.keys(input)) {
    if (!known.has(key)) throw new SettingsError(key, 'is not a setting of the evolver');
  }
  const s = {};
  for (const [key, p] of Object.entries(PARAMETERS)) {
    const value = input[key] === undefined ? p.default : input[key];
    if (value !== undefined) checkNumber(key, p, value);
    s[key] = value;
  }
  for (const [key, c] of Object.entries(CHOICES)) {
    const value = input[key] === undefined ? c.default : input[key];
    if (!c.choices.includes(value)) throw new SettingsError(key, `must be one of ${c.choices.join(', ')}, got ${JSON.stringify(value)}`);
    s[key] = value;
  }
  for (const [key, def] of Object.entries(FLAGS)) {
    const value = input[key] === undefined ? def : input[key];
    if (typeof value !== 'boolean') throw new SettingsError(key, `must be true or false, got ${JSON.stringify(value)}`);
    s[key] = value;
  }
  if (s.maxCodon === undefined) s.maxCodon = Math.min(2 ** s.codonSize - 1, MAX_CODON_LIMIT);
  if (s.minCodon >= s.maxCodon) {
    throw new SettingsError('minCodon', `must be below maxCodon (${s.maxCodon}), got ${s.minCodon}`);
  }
  if (s.minLength > s.maxLength) throw new SettingsError('minLength', `must be at most maxLength (${s.maxLength}), got ${s.minLength}`);
  if (s.elitism >= s.population) throw new SettingsError('elitism', `must be below the population (${s.population}), got ${s.elitism}`);
  if (s.tournamentSize > s.population) {
    throw new SettingsError('tournamentSize', `must be at most the population (${s.population}), got ${s.tournamentSize}`);
  }
  return s;
}

/** The GA's settings' CLI spellings, for messages such as `--generation-gap must be ...`. */
function flagOf(key) {
  return (PARAMETERS[key] || CHOICES[key] || {}).flag || key.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
}

module.exports = { resolveSettings, flagOf, PARAMETERS };
