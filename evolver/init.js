'use strict';
// Initial populations: random genomes of random length, or "sensible initialisation"
// (ramped half-and-half random derivation trees, written out as the codons that derive them).
const { codonFor } = require('./reverse');
const { MAX_EXPANSIONS } = require('./mapper');

// `| 0` (exact: codons stay below 2^31, settings.js) keeps a genome an array of small integers:
// Math.floor's result would make V8 store it as doubles, and every codon's `% alternatives`
// in the mapper would then be a floating-point remainder.
function randomCodon(random, s) {
  return (s.minCodon + random.int(s.maxCodon - s.minCodon + 1)) | 0;
}

function randomGenome(random, s) {
  const length = random.between(s.minLength, s.maxLength);
  const genome = []; // grown by push: packed (new Array(length) would be holey)
  for (let i = 0; i < length; i++) genome.push(randomCodon(random, s));
  return genome;
}

/**
 * Codons of one random derivation tree no deeper than `depth`. `full` prefers alternatives that
 * recurse so branches grow to the limit; otherwise any alternative that fits is equally likely.
 */
function derivationGenome(grammar, random, s, depth, full) {
  const genome = [];
  let budget = MAX_EXPANSIONS; // the tree of a doubling grammar is exponential: stop where the mapper would
  const expand = (rule, remaining) => {
    if (--budget < 0) return;
    const alts = grammar.rules[rule].alts;
    const depths = grammar.altDepth[rule];
    const reads = alts.length > 1 || s.consumeUnit;
    // An alternative fits if it can end within the depth and some codon in range selects it.
    const fits = [];
    for (let a = 0; a < alts.length; a++) {
      if (depths[a] <= remaining && (!reads || codonFor(a, alts.length, s) !== null)) fits.push(a);
    }
    const deep = full ? fits.filter((a) => grammar.altRecursive[rule][a]) : [];
    const pool = deep.length ? deep : fits.length ? fits : alts.map((_, a) => a);
    const choice = pool[random.int(pool.length)];
    if (reads) genome.push(codonFor(choice, alts.length, { ...s, random }) ?? randomCodon(random, s));
    for (const sym of alts[choice]) if (sym >= 0) expand(sym, remaining - 1);
  };
  expand(0, Math.max(depth, grammar.rules[0].minDepth));
  return genome;
}

/**
 * @returns {number[][]} `size` genomes. Sensible initialisation ramps depths from the start
 * rule's minimum to maxInitDepth, alternates grow and full, adds a random tail of half the
 * derivation's length (so crossover and wrapping have material), and retries a few times to
 * avoid duplicate programs.
 */
function initialGenomes(grammar, random, s, size, mapPhenotype) {
  if (s.initialisation === 'random') return Array.from({ length: size }, () => randomGenome(random, s));
  const lo = grammar.rules[0].minDepth;
  const hi = Math.max(lo, s.maxInitDepth);
  const seen = new Set();
  const genomes = [];
  for (let i = 0; i < size; i++) {
    let genome;
    for (let attempt = 0; attempt < 5; attempt++) {
      genome = derivationGenome(grammar, random, s, lo + (i % (hi - lo + 1)), i % 2 === 1);
      const phenotype = mapPhenotype(genome);
      if (!seen.has(phenotype)) { seen.add(phenotype); break; }
    }
    const tail = Math.ceil(genome.length / 2);
    for (let k = 0; k < tail; k++) genome.push(randomCodon(random, s));
    genomes.push(genome.length ? genome : [randomCodon(random, s)]);
  }
  return genomes;
}

module.exports = { initialGenomes, randomCodon };
