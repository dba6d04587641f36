'use strict';
// Readable listing of a compiled program, for debugging the compiler and for curious users.
const { OPCODE_NAMES } = require('./opcodes');

const OPERAND_COUNT = {
  ACT: 1, ACT_ARG: 1, IDLE_IF_NONE: 3, MARK: 1, JUMP: 1, JUMP_FALSE: 1, JUMP_FALSE_KEEP: 1,
  JUMP_TRUE_KEEP: 1, SENSE_JUMP_FALSE: 2, SENSE_ARG_JUMP_FALSE: 3, SENSE: 1, SENSE_ARG: 2,
  SENSE_COLOUR_ARG: 1, SENSE_COLOUR: 1, PUSH: 1, LOAD: 1, STORE: 1, REPEAT_INIT: 1,
  REPEAT_NEXT: 2, CALL: 2,
};

/** One line per instruction: index, opcode, operands. */
function disassemble(compiled) {
  const { code } = compiled;
  const lines = [];
  for (let pc = 0; pc < code.length / 4; pc++) {
    const name = OPCODE_NAMES[code[pc * 4]];
    const operands = Array.from(code.subarray(pc * 4 + 1, pc * 4 + 1 + (OPERAND_COUNT[name] || 0)));
    lines.push(`${String(pc).padStart(4)}  ${name} ${operands.join(' ')}`.trimEnd());
  }
  return lines.join('\n');
}

module.exports = { disassemble };
