'use strict';
// Instruction set of the compiled program (compiler.js writes it, machine.js runs it).
// Each instruction is four int32 words: opcode, a, b, c. Operand meanings are listed per opcode.
// Addresses: >= 0 is a global slot; < 0 is slot (-1 - addr) of the running procedure's frame.

const OPCODE_NAMES = [
  'ACT', //              a=action index: emit the prebuilt action
  'ACT_ARG', //          a=dynamic action index: pop the argument, emit
  'IDLE_IF_NONE', //     a=mark addr, b=jump target, c=idle index: end of a pass or loop iteration
  'MARK', //             a=mark addr: remember the action count at the start of a pass or iteration
  'JUMP', //             a=target
  'JUMP_FALSE', //       a=target: pop, jump if false
  'JUMP_FALSE_KEEP', //  a=target: if top is false jump (keeping it), else pop (short-circuit and)
  'JUMP_TRUE_KEEP', //   a=target: if top is true jump (keeping it), else pop (short-circuit or)
  'SENSE_JUMP_FALSE', // a=string index of reporter, b=target: sense, jump if false
  'SENSE_ARG_JUMP_FALSE', // a=reporter, b=string index of argument, c=target
  'SENSE', //            a=reporter: push its value
  'SENSE_ARG', //        a=reporter, b=string index of argument: push its value
  'SENSE_COLOUR_ARG', // a=reporter: pop a NetLogo colour number, sense with its colour name
  'SENSE_COLOUR', //     push the NetLogo number of the colour name the robot reports
  'PUSH', //             a=number constant index
  'LOAD', //             a=addr
  'STORE', //            a=addr: pop into it
  'ADD', 'SUB', 'MUL', 'DIV', 'LT', 'GT', 'EQ', 'LE', 'GE', 'NE',
  'NOT', 'TRUTH', //     TRUTH: top becomes 1 or 0
  'RANDOM', //           pop n, push an integer in 0..n-1 from the machine's random()
  'REPEAT_INIT', //      a=counter addr: pop the count into it
  'REPEAT_NEXT', //      a=counter addr, b=exit target: leave when done, else count one down
  'CALL', //             a=procedure index, b=node index (for errors)
  'RET',
];

const OP = Object.freeze(Object.fromEntries(OPCODE_NAMES.map((name, i) => [name, i])));

module.exports = { OP, OPCODE_NAMES };
