'use strict';
// The firmware's scalar arithmetic (c_cmd.c cCmdBinop/cCmdBinopFlt, cCmdUnop2/cCmdUnop2Flt,
// cCmdCompare): 32-bit words with the operands' signedness, or single-precision floats as soon as
// one operand or the destination is a float. Words are JS numbers 0..2^32-1.
const { Type, Op, Compare } = require('./constants');

const unsigned = (t) => (t & 1) === 1; // QUICK_UNSIGNED_TEST: UBYTE, UWORD, ULONG (and MUTEX)
const signed = (t) => t === Type.SBYTE || t === Type.SWORD || t === Type.SLONG;

function compare(cc, a, b) {
  switch (cc) {
    case Compare.LT: return a < b;
    case Compare.GT: return a > b;
    case Compare.LTEQ: return a <= b;
    case Compare.GTEQ: return a >= b;
    case Compare.EQ: return a === b;
    case Compare.NEQ: return a !== b;
    default: return false;
  }
}

/** cCmdCompare: unsigned when either operand's type is unsigned, else signed. */
function compareWords(cc, a, b, ta, tb) {
  if (unsigned(ta) || unsigned(tb)) return compare(cc, a >>> 0, b >>> 0);
  return compare(cc, a | 0, b | 0);
}

function divide(a, b, ta, tb, remainder) {
  if (b === 0) return remainder ? a : 0; // x / 0 = 0 and x % 0 = x, the firmware's rule
  const l = signed(ta) ? a | 0 : a >>> 0;
  const r = signed(tb) ? b | 0 : b >>> 0;
  // C converts a mixed signed/unsigned pair to unsigned.
  const both = signed(ta) && signed(tb);
  const x = both ? l : l >>> 0;
  const y = both ? r : r >>> 0;
  return (remainder ? x % y : Math.trunc(x / y)) >>> 0;
}

function binaryWord(op, cc, a, b, ta, tb) {
  switch (op) {
    case Op.ADD: return (a + b) >>> 0;
    case Op.SUB: return (a - b) >>> 0;
    case Op.MUL: return Math.imul(a, b) >>> 0;
    case Op.DIV: return divide(a, b, ta, tb, false);
    case Op.MOD: return divide(a, b, ta, tb, true);
    case Op.AND: return (a & b) >>> 0;
    case Op.OR: return (a | b) >>> 0;
    case Op.XOR: return (a ^ b) >>> 0;
    case Op.CMP: return compareWords(cc, a, b, ta, tb) ? 1 : 0;
    default: return null;
  }
}

function binaryFloat(op, cc, a, b) {
  const f = Math.fround;
  switch (op) {
    case Op.ADD: return f(a + b);
    case Op.SUB: return f(a - b);
    case Op.MUL: return f(a * b);
    case Op.DIV: return b === 0 ? 0 : f(a / b);
    case Op.MOD: return b === 0 ? a : Math.trunc(a) % Math.trunc(b);
    case Op.AND: return Math.trunc(a) & Math.trunc(b);
    case Op.OR: return Math.trunc(a) | Math.trunc(b);
    case Op.XOR: return Math.trunc(a) ^ Math.trunc(b);
    case Op.CMP: return compare(cc, a, b) ? 1 : 0;
    default: return null;
  }
}

function unaryWord(op, cc, v, t) {
  switch (op) {
    case Op.MOV: return v;
    case Op.NEG: return (-(v | 0)) >>> 0;
    case Op.NOT: return v === 0 ? 1 : 0; // logical, not bitwise
    case Op.TST: return compareWords(cc, v, 0, t, t) ? 1 : 0;
    case Op.ABS: return Math.abs(v | 0) >>> 0;
    case Op.SQRT: return 0; // 1.29 takes the square root of floats only; an integer gives 0
    default: return null;
  }
}

function unaryFloat(op, cc, v) {
  switch (op) {
    case Op.MOV: return v;
    case Op.NEG: return -v;
    case Op.NOT: return v === 0 ? 1 : 0;
    case Op.TST: return compare(cc, v, 0) ? 1 : 0;
    case Op.ABS: return Math.abs(v);
    case Op.SQRT: return Math.fround(Math.sqrt(v));
    default: return null;
  }
}

module.exports = { compareWords, binaryWord, binaryFloat, unaryWord, unaryFloat };
