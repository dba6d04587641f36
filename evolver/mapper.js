'use strict';
// Genotype → phenotype: leftmost derivation driven by codons (docs/evolver.md, "Mapping").
// Standard GE (jGE/libGE) by default: a rule with one alternative reads no codon.
// `consumeUnit` (PonyGE2): every expansion reads a codon.

// Rules with one alternative read no codon, so a grammar whose rules double each level
// (`<a> ::= <b><b>`, ...) would expand 2^depth times from a short genome: past this many
// expansions a mapping is invalid, as one that runs out of codons is.
const MAX_EXPANSIONS = 20000;

/**
 * @param {import('./grammar').Grammar} grammar
 * @param {ArrayLike<number>} genome non-negative integer codons
 * @param {{maxWraps?: number, consumeUnit?: boolean, withTerminals?: boolean}} options
 *   withTerminals: also list the derivation's terminals (indices into grammar.terminals, in
 *   order), so the evolver can assemble the program's tokens without re-reading the text
 * @returns {{valid: boolean, phenotype: string|null, used: number, terminals?: number[]}} used =
 *   codons read (may exceed the genome's length when wrapping); an invalid mapping has phenotype null.
 */
function mapGenome(grammar, genome, { maxWraps = 0, consumeUnit = false, withTerminals = false } = {}) {
  const { rules, terminals } = grammar;
  const length = genome.length;
  const limit = length * (maxWraps + 1);
  const stack = [0];
  const derived = []; // the terminals, in order
  let used = 0;
  let expansions = 0;
  while (stack.length) {
    const sym = stack.pop();
    if (sym < 0) {
      derived.push(~sym);
      continue;
    }
    if (++expansions > MAX_EXPANSIONS) return { valid: false, phenotype: null, used };
    const alts = rules[sym].alts;
    let alt;
    if (alts.length === 1 && !consumeUnit) {
      alt = alts[0];
    } else {
      if (used >= limit) return { valid: false, phenotype: null, used };
      alt = alts[genome[used % length] % alts.length];
      used++;
    }
    for (let k = alt.length - 1; k >= 0; k--) stack.push(alt[k]);
  }
  // Joined once at the end: a flat string, cheaper for the phenotype cache to hash and compare
  // than the chain of ~100 concatenations that `+=` would leave.
  const pieces = new Array(derived.length);
  for (let k = 0; k < derived.length; k++) pieces[k] = terminals[derived[k]];
  const phenotype = pieces.join('');
  return withTerminals ? { valid: true, phenotype, used, terminals: derived } : { valid: true, phenotype, used };
}

/** Cuts a bit string into codons of `codonBits` bits (the last one may be shorter): jGE's genome form. */
function bitsToCodons(bits, codonBits) {
  if (!/^[01]*$/.test(bits)) throw new TypeError(`expected a string of 0s and 1s, got '${bits}'`);
  const codons = [];
  for (let i = 0; i < bits.length; i += codonBits) codons.push(parseInt(bits.slice(i, i + codonBits), 2));
  return codons;
}

module.exports = { mapGenome, bitsToCodons, MAX_EXPANSIONS };
