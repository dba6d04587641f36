'use strict';
// Distinct random programs of a shipped grammar, drawn as `evolve` draws its first population
// (random genomes of 15-50 codons, mapped with wrapping; a genome that does not map is skipped).
const lang = require('../../lang');
const { loadGrammar } = require('../../evolver/files-node');
const { resolveSettings } = require('../../evolver/settings');
const { initialGenomes } = require('../../evolver/init');
const { mapGenome } = require('../../evolver/mapper');
const { createRandom } = require('../../evolver/random');

/** @returns {{text: string, compiled: object}[]} at most `count` (fewer if the grammar has fewer) */
function randomProgramsOf(grammarName, count, seed) {
  const grammar = loadGrammar(grammarName);
  const s = resolveSettings({ seed });
  const random = createRandom(seed);
  const seen = new Set();
  for (let batch = 0; seen.size < count && batch < 1000; batch++) {
    for (const genome of initialGenomes(grammar, random, s, 50, (g) => mapGenome(grammar, g, s).phenotype)) {
      const { phenotype } = mapGenome(grammar, genome, s);
      if (phenotype !== null && seen.size < count) seen.add(phenotype);
    }
  }
  return [...seen].map((text) => ({ text, compiled: lang.compile(lang.parse(text)) }));
}

module.exports = { randomProgramsOf };
