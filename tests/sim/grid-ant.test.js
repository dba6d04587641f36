'use strict';
// The grid ant's one-loop fast path (sim/grid-ant.js) must give exactly the general loop's
// result (machine, sim robot, run-program) — every counter, score, visit count and the cycle it
// extrapolated — on evolved and random programs of the Santa Fe grammar and on hand-written
// ones that reach walls, goals, idle passes and all the food; programs outside its vocabulary
// keep the general path.
const lang = require('../../lang');
const { createEvaluator } = require('../../sim/episode');
const { antActions } = require('../../sim/grid-ant');
const { loadGrammar } = require('../../evolver/files-node');
const { mapGenome } = require('../../evolver/mapper');
const { createRandom } = require('../../evolver/random');
const golden = require('../evolver/golden/santa-fe-standard-job.json');

const HAND = [
  'ifelse food-ahead? [ forward ] [ left ifelse food-ahead? [ forward ] [ right ] right left right ifelse food-ahead? [ forward ] [ left ] forward ]',
  'forward', 'left', 'right right forward', 'forever [ forward ]', 'forever [ if food-ahead? [ forward ] ]',
  'if food-ahead? [ forward ]', 'forever [ ]', 'forever [ left ] forward',
  'move left move right move', 'ifelse food-ahead? [ move ] [ right ] move ifelse food-ahead? [ left ] [ move ]',
];

function randomPrograms(count, seed) {
  const grammar = loadGrammar('santa-fe');
  const random = createRandom(seed);
  const programs = [];
  while (programs.length < count) {
    const genome = Array.from({ length: 10 + random.int(120) }, () => random.int(256));
    const { phenotype } = mapGenome(grammar, genome, { maxWraps: 10 });
    if (phenotype !== null) programs.push(phenotype);
  }
  return programs;
}

const evolved = [golden.best.phenotype, ...golden.top.map((e) => e.phenotype), ...golden.bottom.map((e) => e.phenotype)];
const CASES = [
  { arena: 'santa-fe', steps: 615, programs: [...HAND, ...evolved, ...randomPrograms(500, 3)] },
  { arena: 'santa-fe', steps: 3000, programs: [...HAND, ...evolved, ...randomPrograms(100, 4)] },
  { arena: 'hampton-court', steps: 400, programs: [...HAND, ...randomPrograms(150, 5)] },
  { arena: 'chevening', steps: 400, programs: [...HAND, ...randomPrograms(150, 6)] },
  { arena: 'los-altos', steps: 700, programs: [...HAND, ...randomPrograms(150, 7)] },
];

describe.each(CASES)('the ant fast path in $arena ($steps steps)', ({ arena, steps, programs }) => {
  test.each([true, false])('gives the general loop\'s results (cycle detection %s)', (cycleDetection) => {
    const fastSeen = {};
    const generalSeen = {};
    const fast = createEvaluator({ arena, steps, cycleDetection, observe: fastSeen });
    const general = createEvaluator({ arena, steps, cycleDetection, observe: generalSeen, antPath: false });
    let cycled = 0;
    for (const text of programs) {
      const compiled = lang.compile(lang.parse(text));
      expect(antActions(compiled)).not.toBeNull();
      const a = fast(compiled);
      const b = general(compiled);
      if (JSON.stringify(a) !== JSON.stringify(b) || fastSeen.cycle?.at !== generalSeen.cycle?.at) {
        expect({ text, ...a, cycle: fastSeen.cycle }).toEqual({ text, ...b, cycle: generalSeen.cycle });
      }
      if (generalSeen.cycle) cycled += 1;
    }
    if (cycleDetection) expect(cycled).toBeGreaterThan(0);
  });
});

test('programs outside the ant\'s vocabulary keep the general path', () => {
  for (const text of ['left 45', 'backward', 'set x 1 forward', 'if random 2 = 1 [ forward ]', 'to go forward end go', 'if bumped? [ left ] forward', 'turn-around', 'forward terminate']) {
    expect(antActions(lang.compile(lang.parse(text)))).toBeNull();
  }
});
