'use strict';
// The blocks' view of the language's words: which block type stands for which action or
// reporter, and how it looks. Pure data, shared by the definitions, the converter, the
// toolbox and (later) the grammar-from-toolbox builder.

const { PRIMITIVES } = require('../lang/primitives');

// The value input that carries each kind of argument, and the output check of each kind
// of reporter (zelos draws Boolean reporters as hexagons, the others round).
const ARG_INPUT = { degrees: 'ANGLE', ms: 'MS', colour: 'COLOUR' };
const OUTPUT_CHECK = { boolean: 'Boolean', number: 'Number', colour: 'Colour' };

/** The block type of a word: 'colour-ahead?' → 'evobot_colour_ahead'. */
function primitiveBlockType(word) {
  return 'evobot_' + word.replace(/\?$/, '').replace(/-/g, '_');
}

/**
 * One entry per block that stands for an action or reporter, derived from the language's
 * primitives table. A word whose argument is optional (left/right and their angle) gets
 * two blocks: without the input (the profile's default) and with it (type + '_by').
 */
function primitiveBlocks(primitives) {
  const blocks = [];
  for (const p of primitives) {
    const base = {
      word: p.name, kind: p.action ? 'action' : 'reporter', category: p.category,
      output: p.action ? undefined : OUTPUT_CHECK[p.returns],
    };
    const type = primitiveBlockType(p.name);
    if (!p.arg) {
      blocks.push({ ...base, type });
      continue;
    }
    if (p.arg.optional) blocks.push({ ...base, type });
    blocks.push({ ...base, type: p.arg.optional ? `${type}_by` : type, input: ARG_INPUT[p.arg.kind], argKind: p.arg.kind, example: p.arg.example });
  }
  return blocks;
}

const PRIMITIVE_BLOCKS = primitiveBlocks(PRIMITIVES);

const ARITHMETIC_OPS = ['+', '-', '*', '/'];
const COMPARE_OPS = ['<', '>', '=', '<=', '>=', '!='];
const LOGIC_OPS = ['and', 'or'];

// Blocks for the language's structure (control, operators, values). `word` is what the
// block reads as in the behaviour text.
const STRUCTURE_BLOCKS = [
  { type: 'evobot_program', word: null, category: 'control' },
  { type: 'evobot_if', word: 'if', category: 'control' },
  { type: 'evobot_ifelse', word: 'ifelse', category: 'control' },
  { type: 'evobot_repeat', word: 'repeat', category: 'control' },
  { type: 'evobot_forever', word: 'forever', category: 'control' },
  { type: 'evobot_while', word: 'while', category: 'control' },
  { type: 'evobot_arithmetic', word: ARITHMETIC_OPS, category: 'operators' },
  { type: 'evobot_compare', word: COMPARE_OPS, category: 'operators' },
  { type: 'evobot_logic', word: LOGIC_OPS, category: 'operators' },
  { type: 'evobot_not', word: 'not', category: 'operators' },
  { type: 'evobot_random', word: 'random', category: 'operators' },
  { type: 'math_number', word: '<number>', category: 'operators' },
  { type: 'logic_boolean', word: ['true', 'false'], category: 'operators' },
  { type: 'evobot_colour_pick', word: '<colour name>', category: 'sensing' },
  { type: 'evobot_angle', word: '<number>', category: 'motion', inToolbox: false }, // only as the turn-by blocks' shadow
  { type: 'variables_set', word: 'set', category: 'variables', inToolbox: false }, // the dynamic categories offer these
  { type: 'variables_get', word: ':<name>', category: 'variables', inToolbox: false },
  { type: 'procedures_defnoreturn', word: 'to', category: 'procedures', inToolbox: false },
  { type: 'procedures_callnoreturn', word: '<procedure name>', category: 'procedures', inToolbox: false },
];

const BY_TYPE = new Map([...PRIMITIVE_BLOCKS, ...STRUCTURE_BLOCKS].map((b) => [b.type, b]));

/** The language word (or words) a block type stands for; undefined for unknown types. */
function wordForBlockType(type) {
  const entry = BY_TYPE.get(type);
  return entry ? entry.word : undefined;
}

/** The primitive entry for a block type, or undefined. */
function primitiveBlock(type) {
  const entry = BY_TYPE.get(type);
  return entry && entry.kind ? entry : undefined;
}

/** The primitive entry for an action or reporter word, with or without its argument input. */
function blockForWord(word, withArg) {
  return PRIMITIVE_BLOCKS.find((b) => b.word === word && Boolean(b.input) === Boolean(withArg));
}

module.exports = {
  PRIMITIVE_BLOCKS, STRUCTURE_BLOCKS, ARITHMETIC_OPS, COMPARE_OPS, LOGIC_OPS,
  wordForBlockType, primitiveBlock, blockForWord,
};
