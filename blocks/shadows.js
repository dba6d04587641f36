'use strict';
// The default value blocks (Blockly "shadows") that fill each value input, shared by the
// toolbox and the converter so an emptied slot falls back to the same value everywhere.
const { PRIMITIVE_BLOCKS } = require('./words');

const numberShadow = (value) => ({ type: 'math_number', fields: { NUM: value } });

// A primitive's argument slot starts with the example value of the language's table.
const ARG_SHADOW = {
  degrees: (example) => ({ type: 'evobot_angle', fields: { ANGLE: example } }),
  ms: numberShadow,
  colour: (example) => ({ type: 'evobot_colour_pick', fields: { COLOUR: example } }),
};

const INPUT_SHADOWS = {
  ...Object.fromEntries(PRIMITIVE_BLOCKS.filter((b) => b.input)
    .map((b) => [b.type, { [b.input]: ARG_SHADOW[b.argKind](b.example) }])),
  evobot_repeat: { TIMES: numberShadow(4) },
  evobot_random: { MAX: numberShadow(10) },
  evobot_arithmetic: { A: numberShadow(1), B: numberShadow(1) },
  evobot_compare: { A: numberShadow(0), B: numberShadow(10) },
};

/** The default shadow for one input of a block type, or undefined when it has none. */
function shadowFor(blockType, inputName) {
  const shadows = INPUT_SHADOWS[blockType];
  return shadows && shadows[inputName] ? JSON.parse(JSON.stringify(shadows[inputName])) : undefined;
}

/** All of a block type's inputs filled with their shadows (a toolbox entry's `inputs`). */
function shadowInputs(blockType) {
  const shadows = INPUT_SHADOWS[blockType] || {};
  return Object.fromEntries(Object.keys(shadows).map((name) => [name, { shadow: shadowFor(blockType, name) }]));
}

module.exports = { shadowFor, shadowInputs };
