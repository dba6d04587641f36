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
  const zeros = cellCount - nonZero.length;
  let total = zeros;
  for (let i = 0; i < nonZero.length; i += 1) total += nonZero[i] * omega + 1;
  const weighted = form === 'listing';
  let sum = zeros * Math.log2(total);
  for (let i = 0; i < nonZero.length; i += 1) {
    const adjusted = nonZero[i] * omega + 1;
    const bits = -Math.log2(adjusted / total);
    sum += weighted ? adjusted * bits : bits;
  }
  return sum + bonus;
}

module.exports = { mazeFitness, codelength, codelengthOfNonZero, GOAL_BONUS, CODELENGTH_BONUS };
