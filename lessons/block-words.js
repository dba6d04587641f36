'use strict';
// The block words a lesson or challenge may name (`forward`, `obstacle-ahead?`, `ifelse`…), and
// which toolbox block types a list of them allows. Read through blocks/' public functions only.
const { toolboxBlockTypes, wordForBlockType } = require('../blocks');

const wordsOfType = (type) => [].concat(wordForBlockType(type) ?? []);
// Helpers that only hold a value or a name: offered whenever the blocks that take them are.
const isPlaceholder = (word) => /^<.+>$/.test(word) || word.startsWith(':');
const ALWAYS = new Set(['evobot_program', 'math_number', 'evobot_colour_pick', 'logic_boolean']);
const COMES_WITH = { variables_get: 'set', procedures_callnoreturn: 'to' };

let known = null;
/** Every word a block stands for, in toolbox order. */
function blockWords() {
  if (!known) known = [...new Set(toolboxBlockTypes('expert').flatMap(wordsOfType).filter((w) => !isPlaceholder(w) && w !== 'true' && w !== 'false'))];
  return known;
}

/** The toolbox block types that a list of allowed words offers (value helpers and the program block included). */
function allowedBlockTypes(words) {
  const allowed = new Set(words);
  return toolboxBlockTypes('expert').filter((type) => ALWAYS.has(type)
    || (COMES_WITH[type] ? allowed.has(COMES_WITH[type]) : wordsOfType(type).some((w) => allowed.has(w))));
}

module.exports = { blockWords, allowedBlockTypes };
