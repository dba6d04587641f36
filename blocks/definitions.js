'use strict';
// Blockly block definitions as plain JSON (no Blockly import, so Node can inspect them).
// Every visible string is a message key (%{BKY_…}) resolved from blocks/msg/<locale>.json,
// or one of Blockly's own keys where Blockly already says the same thing.
const { iconUri, swatchUri } = require('./icons');
const { FIELD_TYPE } = require('./angle-field');
const { PRIMITIVE_BLOCKS, ARITHMETIC_OPS, COMPARE_OPS, LOGIC_OPS } = require('./words');
const { DEFAULT_PROFILE } = require('../sim/profile');
const { COLOUR_NAMES } = require('../lang/colours');

const ICON_SIZE = 32;

/** The message-key stem of a language word: 'colour-ahead?' → 'COLOUR_AHEAD'. */
function messageStem(word) {
  return word.replace(/\?$/, '').replace(/-/g, '_').toUpperCase();
}

// Blockly builds a block's screen-reader label from its fields, icons included, and reads
// an image without alt text as "empty": so each icon says what it shows.
function icon(name, altKey) {
  return { type: 'field_image', src: iconUri(name), width: ICON_SIZE, height: ICON_SIZE, alt: `%{BKY_${altKey}}` };
}

function primitiveDefinition(entry) {
  const stem = messageStem(entry.word);
  const labelKey = entry.input === 'ANGLE' ? `EVOBOT_${stem}_BY` : `EVOBOT_${stem}`;
  const def = {
    type: entry.type,
    message0: `%1 %{BKY_${labelKey}}`,
    args0: [icon(entry.word, `EVOBOT_${stem}_ICON`)],
    style: `evobot_${entry.category}`,
    tooltip: `%{BKY_${labelKey}_TOOLTIP}`,
  };
  if (entry.input) {
    // The translated label places its input as %1, so it gets a message of its own after
    // the icon; inline inputs keep both on one row.
    def.message0 = '%1';
    def.message1 = `%{BKY_${labelKey}}`;
    def.args1 = [{ type: 'input_value', name: entry.input }];
    def.inputsInline = true;
  }
  if (entry.kind === 'action') {
    def.previousStatement = null;
    def.nextStatement = null;
  } else {
    def.output = entry.output;
  }
  return def;
}

const CONTROL_STYLE = 'evobot_control';
const OPERATOR_STYLE = 'evobot_operators';

function statementBody(name) {
  return { type: 'input_statement', name };
}

const STRUCTURE_DEFINITIONS = [
  {
    // The program's hat: what hangs under it is the body the robot runs again and again.
    type: 'evobot_program',
    message0: '%1 %{BKY_EVOBOT_PROGRAM}',
    args0: [icon('program', 'EVOBOT_PROGRAM_ICON')],
    message1: '%1',
    args1: [statementBody('DO')],
    style: 'evobot_hat',
    tooltip: '%{BKY_EVOBOT_PROGRAM_TOOLTIP}',
  },
  controlDefinition('evobot_if', '%{BKY_CONTROLS_IF_MSG_IF} %1', [conditionInput()], '%{BKY_CONTROLS_IF_TOOLTIP_1}'),
  controlDefinition('evobot_ifelse', '%{BKY_CONTROLS_IF_MSG_IF} %1', [conditionInput()], '%{BKY_CONTROLS_IF_TOOLTIP_2}', { withElse: true }),
  controlDefinition('evobot_repeat', '%{BKY_CONTROLS_REPEAT_TITLE}', [{ type: 'input_value', name: 'TIMES' }],
    '%{BKY_CONTROLS_REPEAT_TOOLTIP}', { inline: true }),
  // A forever loop can still have blocks after it: the language allows (unreachable)
  // statements there, and the blocks must be able to say everything the text can.
  controlDefinition('evobot_forever', '%1 %{BKY_EVOBOT_FOREVER}', [icon('forever', 'EVOBOT_FOREVER_ICON')], '%{BKY_EVOBOT_FOREVER_TOOLTIP}'),
  controlDefinition('evobot_while', '%{BKY_CONTROLS_WHILEUNTIL_OPERATOR_WHILE} %1', [conditionInput()],
    '%{BKY_CONTROLS_WHILEUNTIL_TOOLTIP_WHILE}'),
  binaryDefinition('evobot_arithmetic', ARITHMETIC_OPS, 'Number', { '-': '−', '*': '×', '/': '÷' }),
  binaryDefinition('evobot_compare', COMPARE_OPS, 'Boolean', { '<=': '≤', '>=': '≥', '!=': '≠' }),
  binaryDefinition('evobot_logic', LOGIC_OPS, 'Boolean', {
    and: '%{BKY_LOGIC_OPERATION_AND}', or: '%{BKY_LOGIC_OPERATION_OR}',
  }),
  {
    type: 'evobot_not',
    message0: '%{BKY_LOGIC_NEGATE_TITLE}',
    args0: [{ type: 'input_value', name: 'BOOL' }],
    output: 'Boolean',
    style: OPERATOR_STYLE,
    tooltip: '%{BKY_LOGIC_NEGATE_TOOLTIP}',
  },
  {
    type: 'evobot_random',
    message0: '%{BKY_EVOBOT_RANDOM}',
    args0: [{ type: 'input_value', name: 'MAX' }],
    inputsInline: true,
    output: 'Number',
    style: OPERATOR_STYLE,
    tooltip: '%{BKY_EVOBOT_RANDOM_TOOLTIP}',
  },
  {
    type: 'evobot_colour_pick',
    message0: '%1',
    args0: [{ type: 'field_dropdown', name: 'COLOUR', options: colourOptions() }],
    output: 'Colour',
    style: 'evobot_sensing',
    tooltip: '%{BKY_EVOBOT_COLOUR_VALUE_TOOLTIP}',
  },
  {
    // Degrees for the turn-by blocks, within one full turn: typed, or set on a dial (blocks/angle-field.js).
    type: 'evobot_angle',
    message0: '%{BKY_EVOBOT_ANGLE}',
    args0: [{ type: FIELD_TYPE, name: 'ANGLE', value: DEFAULT_PROFILE.turnAngleDeg, min: 0, max: 360 }],
    output: 'Number',
    style: 'evobot_motion',
    tooltip: '%{BKY_EVOBOT_ANGLE_TOOLTIP}',
  },
];

function conditionInput() {
  return { type: 'input_value', name: 'COND' };
}

/** A C-shaped control block: a header row, the DO body and, for if-else, an ELSE body. */
function controlDefinition(type, header, headerArgs, tooltip, { withElse = false, inline = false } = {}) {
  const def = { type, message0: header, args0: headerArgs, message1: '%1', args1: [statementBody('DO')] };
  if (withElse) Object.assign(def, { message2: '%{BKY_CONTROLS_IF_MSG_ELSE} %1', args2: [statementBody('ELSE')] });
  if (inline) def.inputsInline = true;
  return { ...def, previousStatement: null, nextStatement: null, style: CONTROL_STYLE, tooltip };
}

function binaryDefinition(type, ops, output, labels) {
  return {
    type,
    message0: '%1 %2 %3',
    args0: [
      { type: 'input_value', name: 'A' },
      { type: 'field_dropdown', name: 'OP', options: ops.map((op) => [labels[op] || op, op]) },
      { type: 'input_value', name: 'B' },
    ],
    inputsInline: true,
    output,
    style: OPERATOR_STYLE,
    tooltip: `%{BKY_EVOBOT_${type.slice('evobot_'.length).toUpperCase()}_TOOLTIP}`,
  };
}

/** Colour names in NetLogo order, each shown as a swatch whose alt text is its translated name. */
function colourOptions() {
  return COLOUR_NAMES.map((name) => [
    { src: swatchUri(DEFAULT_PROFILE.colourTable[name]), width: 24, height: 24, alt: `%{BKY_EVOBOT_COLOUR_${name.toUpperCase()}}` },
    name,
  ]);
}

/** Every block definition of ours, as the JSON array Blockly's defineBlocksWithJsonArray takes. */
function blockDefinitions() {
  return [...PRIMITIVE_BLOCKS.map(primitiveDefinition), ...STRUCTURE_DEFINITIONS];
}

module.exports = { blockDefinitions, messageStem };
