'use strict';
// The GA's variation and selection operators, per docs/evolver.md ("Search"). Pure functions
// of their inputs and a seeded generator.
const { randomCodon } = require('./init');

/**
 * Parent selection over one population. Invalid individuals (fitness null) are never chosen;
 * if none is valid, every individual is equally likely, so a run can still climb out.
 */
function createSelector(population, s, random) {
  const valid = [];
  for (let i = 0; i < population.length; i++) if (population[i].fitness !== null) valid.push(i);
  if (valid.length === 0) return () => population[random.int(population.length)];
  if (s.selection === 'tournament') {
    return () => {
      let best = valid[random.int(valid.length)];
      for (let k = 1; k < s.tournamentSize; k++) {
        const other = valid[random.int(valid.length)];
        if (population[other].fitness > population[best].fitness) best = other;
      }
      return population[best];
    };
  }
  // Roulette wheel on fitness shifted to be positive: the worst valid individual keeps a
  // small share (1% of the spread) so that it is unlikely but possible.
  let min = Infinity;
  let max = -Infinity;
  for (const i of valid) { min = Math.min(min, population[i].fitness); max = Math.max(max, population[i].fitness); }
  const floor = max > min ? (max - min) * 0.01 : 1;
  const cumulative = new Float64Array(valid.length);
  let total = 0;
  valid.forEach((i, k) => { total += population[i].fitness - min + floor; cumulative[k] = total; });
  return () => {
    const r = random.next() * total;
    let lo = 0;
    let hi = valid.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (cumulative[mid] > r) hi = mid; else lo = mid + 1;
    }
    return population[valid[lo]];
  };
}

/** Variable-length one-point crossover; each cut lies within that parent's used codons. */
function crossover(a, b, random) {
  const cutA = cutPoint(a, random);
  const cutB = cutPoint(b, random);
  return [spliced(a.genome, cutA, b.genome, cutB), spliced(b.genome, cutB, a.genome, cutA)];
}

/** x's codons before cutX, then y's from cutY: one array, no intermediate slices. */
function spliced(x, cutX, y, cutY) {
  const out = x.slice(0, cutX); // packed, as the parents are (a preallocated array would be holey)
  for (let j = cutY; j < y.length; j++) out.push(y[j]);
  return out;
}

function cutPoint(parent, random) {
  const effective = Math.min(parent.used, parent.genome.length);
  return effective > 0 ? 1 + random.int(effective) : random.int(parent.genome.length + 1);
}

/** Point mutation: each codon is replaced by a random one with probability p. */
function mutate(genome, p, random, s) {
  if (p > 0) for (let i = 0; i < genome.length; i++) if (random.next() < p) genome[i] = randomCodon(random, s);
  return genome;
}

/**
 * Duplication and pruning (libGE/jGE). Both only touch codons past the used ones, so they
 * never change the phenotype of an individual that did not wrap.
 */
function duplicateAndPrune(genome, used, s, random) {
  if (used === 0 || used > genome.length) return genome;
  let out = genome;
  if (s.pruning > 0 && random.next() < s.pruning) out = out.slice(0, used);
  if (s.duplication > 0 && random.next() < s.duplication && out.length < s.maxGenomeLength) {
    const count = 1 + random.int(used);
    const from = random.int(used - count + 1);
    out = out.slice(0, used).concat(out.slice(from, from + count), out.slice(used)).slice(0, s.maxGenomeLength);
  }
  return out;
}

module.exports = { createSelector, crossover, mutate, duplicateAndPrune };
