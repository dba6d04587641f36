'use strict';
// The block words a lesson or challenge may name (`forward`, `obstacle-ahead?`, `ifelse`…), and
// which toolbox block types a list of them allows. Read through blocks/' public functions only.
const { toolboxBlockTypes, wordForBlockType } = require('../blocks');

const wordsOfType = (type) => [].concat(wordForBlockType(type) ?? []);
const isPlaceholder = (word) => /^<.+>$/.test(word) || word.startsWith(':');
// Helpers that hold a value or a name come with the blocks that take them.
const COMES_WITH = {
  evobot_colour_pick: ['colour-ahead?', 'colour', 'set', '='],
  logic_boolean: ['if', 'ifelse', 'while', 'and', 'or', 'not', 'set'],
  math_number: ['repeat', 'wait', 'set', 'random', '+', '-', '*', '/', '<', '>', '=', '<=', '>=', '!='],
  variables_get: ['set'],
  procedures_callnoreturn: ['to'],
};

let known = null;
/** Every word a block stands for, in toolbox order. */
function blockWords() {
  if (!known) known = [...new Set(toolboxBlockTypes('expert').flatMap(wordsOfType).filter((w) => !isPlaceholder(w) && w !== 'true' && w !== 'false'))];
  return known;
}

/** The toolbox block types that a list of allowed words offers (value helpers and the program block included). */
function allowedBlockTypes(words) {
  const allowed = new Set(words);
  return toolboxBlockTypes('expert').filter((type) => type === 'evobot_program'
    || (COMES_WITH[type] ? COMES_WITH[type].some((w) => allowed.has(w)) : wordsOfType(type).some((w) => allowed.has(w))));
}

/** The words of the blocks a toolbox level offers (a challenge that allows "the whole toolbox"). */
function levelWords(level) {
  const words = new Set(toolboxBlockTypes(level).flatMap(wordsOfType));
  return blockWords().filter((w) => words.has(w));
}

module.exports = { blockWords, allowedBlockTypes, levelWords };
