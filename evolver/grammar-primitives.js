'use strict';
// Which behaviour-language primitives a grammar's terminals mention (for `grammar check`):
// words are read the way the language reads them (case, `_`/`-`, `ROBOT::`, color/colour).
const { primitive, KEYWORDS } = require('../lang/primitives');

const WORD = /[A-Za-z][A-Za-z0-9_:?-]*/g;
const NAMED_COLOUR_SENSOR = /^colour-ahead-[a-z]+\?$/;

function canonical(word) {
  return word.toLowerCase().replace(/_/g, '-').replace(/^robot::/, '').replace(/color/g, 'colour');
}

/** @returns {string[]} canonical primitive names, then control keywords, each once, sorted within its group */
function primitivesUsed(grammar) {
  const prims = new Set();
  const keywords = new Set();
  for (const text of grammar.terminals) {
    for (const raw of text.match(WORD) || []) {
      const word = canonical(raw);
      const entry = primitive(word);
      if (entry) prims.add(entry.name);
      else if (NAMED_COLOUR_SENSOR.test(word)) prims.add('colour-ahead?');
      else if (KEYWORDS.includes(word)) keywords.add(word);
    }
  }
  return [...[...prims].sort(), ...[...keywords].sort()];
}

module.exports = { primitivesUsed };
