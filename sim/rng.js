'use strict';
// A small seeded generator (mulberry32): 32-bit integer arithmetic only, so every JavaScript
// engine produces the same sequence. Episodes never read the wall clock or Math.random.

/** @returns {{next(): number, draws(): number}} next() is uniform in [0, 1) */
function createRng(seed) {
  let state = (Number(seed) >>> 0) ^ 0x9e3779b9;
  let count = 0;
  return {
    next() {
      count += 1;
      state = (state + 0x6d2b79f5) | 0;
      let t = state;
      t = Math.imul(t ^ (t >>> 15), t | 1);
      t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
      return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    },
    /** How many numbers were drawn so far (the cycle detector needs to know). */
    draws: () => count,
  };
}

module.exports = { createRng };
