'use strict';
// The thesis's two scores. Maze fitness: eq. 4.1/4.2. Interestingness: the compression codelength
// of the visit counts, as listing 5.3 computes it (the default) or as eq. 5.1 writes it.

const GOAL_BONUS = 5000; // eq. 4.1
const CODELENGTH_BONUS = 500000; // section 5.2.4: added "to separate the small and large values"

/**
 * f = (Ms − Cs) − 5·Oc + B − 2·T  (eq. 4.2), higher is better.
 * @param {{maxSteps:number, steps:number, obstaclesDetected:number, goalReached:boolean, turns:number}} r
 *   maxSteps = Ms (the budget), steps = Cs (steps used: until the goal, or the budget),
 *   obstaclesDetected = Oc, turns = T (turn actions, whatever their angle)
 */
function mazeFitness({ maxSteps, steps, obstaclesDetected, goalReached, turns }) {
  return (maxSteps - steps) - 5 * obstaclesDetected + (goalReached ? GOAL_BONUS : 0) - 2 * turns;
}

/**
 * Codelength of the visit counts C (one per cell) with weight ω and add-one smoothing:
 *   total = Σ_u (ω·C_u + 1),  P_ρ = (ω·C_ρ + 1) / total
 *   'listing' (listing 5.3, the default): I = Σ_ρ (ω·C_ρ + 1) · −log2 P_ρ
 *   'eq5.1'   (the text's equation):      I = Σ_ρ −log2 P_ρ
 * plus `bonus` (0, or CODELENGTH_BONUS as the thesis's GE runs added). Higher = more interesting.
 */
function codelength(counts, options = {}) {
  const nonZero = [];
  for (let i = 0; i < counts.length; i += 1) if (counts[i] !== 0) nonZero.push(counts[i]);
  return codelengthOfNonZero(nonZero, counts.length, options);
}

/**
 * The same codelength from the non-zero counts alone (in cell order) and the number of cells:
 * unvisited cells all have adjusted count 1, so they share one term. The episode runner calls
 * this with the cells it saw visited, which costs O(visited cells) instead of O(arena).
 */
function codelengthOfNonZero(nonZero, cellCount, { omega = 1, form = 'listing', bonus = 0 } = {}) {
  if (form !== 'listing' && form !== 'eq5.1') throw new Error(`codelength form must be 'listing' or 'eq5.1', got ${JSON.stringify(form)}`);
  return codelengthOfFirst(nonZero, nonZero.length, cellCount, omega, form === 'listing') + bonus;
}

/**
 * The same sum over nonZero[0 .. length) ('listing' form when weighted, else eq. 5.1's), no bonus:
 * the episode runner's call, on its buffer of visited cells' counts without a view of it.
 */
function codelengthOfFirst(nonZero, length, cellCount, omega, weighted) {
  const zeros = cellCount - length;
  let total = zeros;
  for (let i = 0; i < length; i += 1) total += nonZero[i] * omega + 1;
  let sum = zeros * Math.log2(total);
  const table = bitsTable(total, omega);
  for (let i = 0; i < length; i += 1) {
    const count = nonZero[i];
    const adjusted = count * omega + 1;
    let bits;
    if (count < TABLED_COUNTS && table.known[count] === table.stamp) {
      bits = table.bits[count];
    } else {
      bits = -Math.log2(adjusted / total);
      if (count < TABLED_COUNTS) {
        table.bits[count] = bits;
        table.known[count] = table.stamp;
      }
    }
    sum += weighted ? adjusted * bits : bits;
  }
  return sum;
}

// An episode's visit counts are small whole numbers, and the evolver's episodes nearly all have
// the same total (cells + steps), so the same few logarithms recur: each is computed once, by
// the very expression above, and looked up after (the same floats, at a fraction of the cost).
const TABLED_COUNTS = 4096;
const tabled = { total: NaN, omega: NaN, stamp: 0, bits: new Float64Array(TABLED_COUNTS), known: new Uint32Array(TABLED_COUNTS) };

/** The logarithm table for this total and weight (a new stamp forgets the last one's entries). */
function bitsTable(total, omega) {
  if (total !== tabled.total || omega !== tabled.omega) {
    tabled.total = total;
    tabled.omega = omega;
    tabled.stamp += 1;
  }
  return tabled;
}

module.exports = { mazeFitness, codelength, codelengthOfFirst, GOAL_BONUS, CODELENGTH_BONUS };
