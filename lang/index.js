'use strict';
// The behaviour language: parse text to the AST, print it back, compile it, run it.
// See docs/language.md for the AST and the machine contract.
const { parse, parseTokens } = require('./parser');
const { print, printExpr } = require('./printer');
const { compile } = require('./compiler');
const { createMachine, MAX_CALL_DEPTH, MAX_CALLS_PER_STEP } = require('./machine');
const { LangError } = require('./errors');
const { disassemble } = require('./disassemble');

module.exports = {
  parse, parseTokens, print, printExpr, compile, createMachine, disassemble, LangError, MAX_CALL_DEPTH, MAX_CALLS_PER_STEP,
};
