'use strict';
// What a canonical word means to the parser: a keyword, a primitive, a colour, a named colour
// sensor (colour-ahead-red?) or nothing built in. Shared by the parser (reading) and the
// compiler (checking ASTs that come from blocks rather than text).
const { KEYWORDS, primitive, primitiveWords } = require('./primitives');
const { memoize } = require('./words');
const { COLOUR_NAMES, britishSpelling, canonicalColourName } = require('./colours');

const KEYWORD_SET = new Set(KEYWORDS);
const NAMED_COLOUR_SENSOR = /^colour-ahead-(.+)\?$/;

/**
 * @returns {{kind:'keyword'} | {kind:'action'|'reporter', entry} | {kind:'colour-sensor', colour}
 *           | {kind:'colour', colour} | null}
 */
function lookUp(word) {
  if (KEYWORD_SET.has(word)) return { kind: 'keyword' };
  const british = britishSpelling(word);
  const entry = primitive(word) || primitive(british);
  if (entry) return { kind: entry.action ? 'action' : 'reporter', entry };
  const named = NAMED_COLOUR_SENSOR.exec(british);
  if (named && canonicalColourName(named[1])) return { kind: 'colour-sensor', colour: canonicalColourName(named[1]) };
  const colour = canonicalColourName(word);
  if (colour) return { kind: 'colour', colour };
  return null;
}

const builtIn = memoize(lookUp);

const BUILT_IN_WORDS = Object.freeze([
  ...KEYWORDS, ...primitiveWords(), ...COLOUR_NAMES,
  ...COLOUR_NAMES.map((c) => `colour-ahead-${c}?`),
]);

/** Every built-in word, for "did you mean" suggestions. */
function builtInWords() {
  return BUILT_IN_WORDS;
}

module.exports = { builtIn, builtInWords };
