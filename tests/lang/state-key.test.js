'use strict';
// Property: two moments with equal stateKey() have the same future under the same sensor answers.
const { compile, createMachine, LangError } = require('../../lang');
const { randomProgram, createRandom } = require('../../lang/testing/random-ast');

const PREFIX_STEPS = 40;
const FUTURE_STEPS = 25;

// Sensor answers from a seeded stream; `colour` answers a colour name.
function streamSensors(seed) {
  const random = createRandom(seed);
  return (name) => {
    const r = random();
    if (name === 'colour') return r < 0.5 ? 'red' : 'green';
    if (name === 'distance') return Math.floor(r * 4) * 5;
    return r < 0.5;
  };
}

// A machine run `steps` steps on the prefix answers, then switched to the shared future answers.
function machineAt(compiled, steps, futureSeed) {
  let sense = streamSensors(7);
  const machine = createMachine(compiled, { sense: (name, arg) => sense(name, arg) });
  for (let i = 0; i < steps; i++) machine.next();
  const key = machine.stateKey();
  sense = streamSensors(futureSeed);
  const future = [];
  for (let i = 0; i < FUTURE_STEPS; i++) {
    const action = machine.next();
    future.push([action.name, action.arg, action.node]);
  }
  return { key, future };
}

test('equal keys imply equal futures on 150 random programs', () => {
  let comparedPairs = 0;
  for (let seed = 1; seed <= 150; seed++) {
    const compiled = compile(randomProgram(seed, { maxDepth: 3, maxStatements: 3 }));
    if (compiled.usesRandom) continue;
    let keys;
    try {
      const probe = createMachine(compiled, { sense: streamSensors(7) });
      keys = Array.from({ length: PREFIX_STEPS }, () => { probe.next(); return probe.stateKey(); });
    } catch (err) {
      if (err instanceof LangError) continue; // runaway recursion: no future to compare
      throw err;
    }
    let pairs = 0;
    for (let i = 0; i < keys.length && pairs < 4; i++) {
      for (let j = i + 1; j < keys.length && pairs < 4; j++) {
        if (keys[i] !== keys[j]) continue;
        pairs++;
        try {
          const a = machineAt(compiled, i + 1, seed);
          const b = machineAt(compiled, j + 1, seed);
          expect({ seed, i, j, future: b.future }).toEqual({ seed, i, j, future: a.future });
        } catch (err) {
          if (!(err instanceof LangError)) throw err;
        }
      }
    }
    comparedPairs += pairs;
  }
  expect(comparedPairs).toBeGreaterThan(50); // the property was really exercised
});
