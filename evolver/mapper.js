'use strict';
// Genotype → phenotype: leftmost derivation driven by codons (docs/evolver.md, "Mapping").
// Standard GE (jGE/libGE) by default: a rule with one alternative reads no codon.
// `consumeUnit` (PonyGE2): every expansion reads a codon.

// Rules with one alternative read no codon, so a grammar whose rules double each level
// (`<a> ::= <b><b>`, ...) would expand 2^depth times from a short genome: past this many
// expansions a mapping is invalid, as one that runs out of codons is.
const MAX_EXPANSIONS = 20000;

// The derivation's work space, shared by every mapping (each runs to its end synchronously) and
// grown when a derivation needs more: a mapping allocates only what it returns.
let stack = new Int32Array(1024);
let derived = new Int32Array(1024); // the terminals, in order
const pieces = [];

function grown(buffer, needed) {
  const bigger = new Int32Array(Math.max(needed, buffer.length * 2));
  bigger.set(buffer);
  return bigger;
}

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
  let top = 0;
  stack[top++] = 0;
  let count = 0;
  let used = 0;
  let at = 0; // used mod length: where the next codon is read (wrapping to the start)
  let expansions = 0;
  while (top > 0) {
    const sym = stack[--top];
    if (sym < 0) {
      if (count === derived.length) derived = grown(derived, count + 1);
      derived[count++] = ~sym;
      continue;
    }
    if (++expansions > MAX_EXPANSIONS) return { valid: false, phenotype: null, used };
    const alts = rules[sym].alts;
    let alt;
    if (alts.length === 1 && !consumeUnit) {
      alt = alts[0];
    } else {
      if (used >= limit) return { valid: false, phenotype: null, used };
      alt = alts[genome[at] % alts.length];
      used++;
      if (++at === length) at = 0;
    }
    if (top + alt.length > stack.length) stack = grown(stack, top + alt.length);
    for (let k = alt.length - 1; k >= 0; k--) stack[top++] = alt[k];
  }
  // Joined once at the end: a flat string, cheaper for the phenotype cache to hash and compare
  // than the chain of ~100 concatenations that `+=` would leave.
  pieces.length = count;
  for (let k = 0; k < count; k++) pieces[k] = terminals[derived[k]];
  const phenotype = pieces.join('');
  pieces.length = 0;
  if (!withTerminals) return { valid: true, phenotype, used };
  const list = new Array(count);
  for (let k = 0; k < count; k++) list[k] = derived[k];
  return { valid: true, phenotype, used, terminals: list };
}

/** Cuts a bit string into codons of `codonBits` bits (the last one may be shorter): jGE's genome form. */
function bitsToCodons(bits, codonBits) {
  if (!/^[01]*$/.test(bits)) throw new TypeError(`expected a string of 0s and 1s, got '${bits}'`);
  const codons = [];
  for (let i = 0; i < bits.length; i += codonBits) codons.push(parseInt(bits.slice(i, i + codonBits), 2));
  return codons;
}

module.exports = { mapGenome, bitsToCodons, MAX_EXPANSIONS };
