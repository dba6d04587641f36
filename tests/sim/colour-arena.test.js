'use strict';
// The rebuilt colour arena (tools/design-worlds/colour-arena.json, issue 14, docs/table-4-1.md)
// against chapter 5: the thesis's highest-fitness behaviours (listings 5.5 and 5.7) rank in the
// top quarter of 1,000 random programs of their own grammars by codelength (mean over the arena's
// start poses, 300 steps), and every colour a shipped grammar names can be seen on its floor.
// The built-in `colour` arena fails both (60-65 % of random programs rank above the listings; no
// brown, sky and eight more colours), which the last test checks.
const path = require('path');
const { loadArena } = require('../../sim/arenas/load-node');
const { getArena } = require('../../sim/arenas');
const { LISTINGS, listingRank, shippedGrammarColours, visibleColours } = require('../../tools/design-worlds/colour-measure');
const { randomProgramsOf } = require('../../tools/design-worlds/random-programs');

const rebuilt = () => loadArena(path.join(__dirname, '../../tools/design-worlds/colour-arena.json'));

test.each(Object.entries(LISTINGS))('%s ranks in the top quarter of 1,000 random %s programs', (listing, grammar) => {
  const rank = listingRank(rebuilt(), listing, randomProgramsOf(grammar, 1000, 5));
  expect(rank.of).toBe(1000);
  expect(rank.share).toBeLessThanOrEqual(0.25);
});

/** The colours a shipped grammar names that the arena never shows (a 20 cm square at least). */
function unseen(arena) {
  const area = visibleColours(arena);
  const missing = [];
  for (const [grammar, colours] of Object.entries(shippedGrammarColours())) {
    for (const colour of colours) {
      const seen = colour === arena.boundary.colour || colour === arena.floor || (area.get(colour) || 0) >= 400;
      if (!seen) missing.push(`${grammar}: ${colour}`);
    }
  }
  return missing;
}

test('every colour a shipped grammar names is on its floor or is the boundary wall', () => {
  expect(unseen(rebuilt())).toEqual([]);
});

test('the built-in colour arena misses Example 2\'s brown and sky (what the rebuild fixes)', () => {
  expect(unseen(getArena('colour'))).toEqual(expect.arrayContaining(['colours-example2: brown', 'colours-example2: sky']));
});
