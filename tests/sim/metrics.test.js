'use strict';
const { mazeFitness, codelength, GOAL_BONUS, CODELENGTH_BONUS } = require('../../sim/metrics');

describe('maze fitness (eq. 4.2)', () => {
  test('Table 4.1 experiment 1 figures: (300 − 157) − 5·6 + 5000 − 2·60', () => {
    expect(mazeFitness({ maxSteps: 300, steps: 157, obstaclesDetected: 6, goalReached: true, turns: 60 })).toBe(4993);
  });

  test('no bonus without the goal', () => {
    expect(mazeFitness({ maxSteps: 300, steps: 300, obstaclesDetected: 4, goalReached: false, turns: 10 })).toBe(-40);
    expect(GOAL_BONUS).toBe(5000);
  });
});

describe('codelength (listing 5.3 and eq. 5.1)', () => {
  // counts 0, 1, 3 with ω = 1: adjusted 1, 2, 4; total 7.
  // listing: 1·log2(7) + 2·log2(7/2) + 4·log2(7/4) = 9.651484…; eq. 5.1: log2(7) + log2(3.5) + log2(1.75)
  test('listing form weights each term by ω·C + 1', () => {
    expect(codelength([0, 1, 3])).toBeCloseTo(9.6514844544, 9);
  });

  test('eq. 5.1 form sums −log2 P only', () => {
    expect(codelength([0, 1, 3], { form: 'eq5.1' })).toBeCloseTo(5.4220647662, 9);
  });

  test('ω weights the counts: ω = 2 gives adjusted 1, 3, 7 over 11', () => {
    expect(codelength([0, 1, 3], { omega: 2 })).toBeCloseTo(13.6473758484, 9);
    expect(codelength([0, 1, 3], { omega: 2, form: 'eq5.1' })).toBeCloseTo(5.9859774331, 9);
  });

  test('all-zero counts: n cells of probability 1/n each', () => {
    expect(codelength(new Uint32Array(8))).toBeCloseTo(24, 12);
  });

  test('the optional bonus is added as is', () => {
    expect(codelength([0, 1, 3], { bonus: CODELENGTH_BONUS })).toBeCloseTo(500009.6514844544, 6);
  });

  test('the table of logarithms gives the very floats the formula gives, whatever the totals and counts in turn', () => {
    // The formula with no table, its terms in codelength's order (the unvisited cells' shared
    // term, then each visited cell's): what the sum must equal bit for bit.
    const direct = (counts, omega, weighted) => {
      const nonZero = counts.filter((c) => c !== 0);
      let total = counts.length - nonZero.length;
      for (const c of nonZero) total += c * omega + 1;
      let sum = (counts.length - nonZero.length) * Math.log2(total);
      for (const c of nonZero) {
        const bits = -Math.log2((c * omega + 1) / total);
        sum += weighted ? (c * omega + 1) * bits : bits;
      }
      return sum;
    };
    let seed = 7;
    const next = (n) => { seed = (Math.imul(seed, 1103515245) + 12345) >>> 0; return seed % n; };
    for (let round = 0; round < 300; round += 1) {
      // Mostly small counts (the table's), some beyond it, and totals that repeat and change.
      const counts = Array.from({ length: 1 + next(60) }, () => (next(3) === 0 ? next(next(2) ? 8 : 6000) : 0));
      const omega = [1, 0.5, 3, 1 / 3][round % 4];
      const weighted = round % 5 !== 0;
      for (let again = 0; again < 2; again += 1) {
        expect(codelength(counts, { omega, form: weighted ? 'listing' : 'eq5.1' })).toBe(direct(counts, omega, weighted));
      }
    }
  });

  test('an unknown form is refused', () => {
    expect(() => codelength([1], { form: 'zip' })).toThrow(/listing.*eq5\.1/);
  });
});
