'use strict';
// Arena files: built-in arenas with fields changed, removed or multiplied, as JSON text (mutated
// too); what validates must build a world and run a few steps.
const { getArena, builtInNames, parseArenaText } = require('../../sim/arenas');
const { runEpisode } = require('../../sim/episode');
const lang = require('../../lang');
const { mutateJson, mutateText, isUserFacing } = require('../mutate');

const PROGRAM = lang.parse('ifelse obstacle-ahead? [ left ] [ forward ] if colour-ahead? red [ right 45 ]');
const BASES = builtInNames().map((name) => JSON.parse(JSON.stringify(getArena(name))));

module.exports = {
  name: 'arena',
  ciCount: 100, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'sim/arenas parseArenaText (JSON, validator, bounds) and a 5-step episode in what it accepts',
  generate: (random) => {
    const doc = mutateJson(random.pick(BASES), random, random.int(3));
    const text = JSON.stringify(doc);
    return random.chance(0.1) ? mutateText(text, random) : text;
  },
  run(text) {
    let arena;
    try {
      arena = parseArenaText(text, 'fuzz.json');
    } catch (err) {
      if (isUserFacing(err)) return 'rejected';
      throw err;
    }
    runEpisode({ program: PROGRAM, arena, steps: 5, seed: 0 });
    return 'accepted';
  },
};
