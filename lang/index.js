'use strict';
// The behaviour language: parse text to the AST, print it back, compile it, run it.
// See docs/language.md for the AST and the machine contract.
// The printer and the disassembler load on first use: most commands and every evaluation
// worker only parse, compile and run, and each module loaded is start-up time.
const { parse, parseTokens } = require('./parser');
const { compile } = require('./compiler');
const { createMachine, MAX_CALL_DEPTH, MAX_CALLS_PER_STEP } = require('./machine');
const { LangError } = require('./errors');

module.exports = {
  parse, parseTokens, compile, createMachine, LangError, MAX_CALL_DEPTH, MAX_CALLS_PER_STEP,
  get print() { return require('./printer').print; },
  get printExpr() { return require('./printer').printExpr; },
  get disassemble() { return require('./disassemble').disassemble; },
};
