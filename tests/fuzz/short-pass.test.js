'use strict';
// The fuzz script's short pass in the fast suite (issue 15): every target (fuzz/targets/) gets
// its `ciCount` inputs of a fixed seed and must neither crash nor take more than a second on
// one input. The long passes are `npm run fuzz -- --seed S --count N` (docs/hardening.md).
const { loadTargets, fuzzTarget, inputOf } = require('../../fuzz');

const SEED = 20261221;
for (const target of loadTargets()) {
  const body = () => {
    const result = fuzzTarget(target, { seed: SEED, to: target.ciCount });
    expect(result.inputs).toBe(target.ciCount);
    expect(result.crashes.map((c) => `input ${c.index}: ${c.message}`)).toEqual([]);
    expect(result.slow).toEqual([]);
    expect(result.accepted).toBeGreaterThan(0); // the inputs reach past the first check
  };
  test(`${target.name}: ${target.ciCount} inputs, no crash, none slow (${target.about})`, body, 60000);
}

test('an input is made again from its seed and index', () => {
  const [target] = loadTargets();
  expect(JSON.stringify(inputOf(target, 5, 77))).toBe(JSON.stringify(inputOf(target, 5, 77)));
  expect(JSON.stringify(inputOf(target, 5, 77))).not.toBe(JSON.stringify(inputOf(target, 5, 78)));
});
