'use strict';
// Seeded randomness for the evolver: one generator per stream, and seeds derived from
// (seed, run, generation, individual) so a result never depends on worker count or timing.

/** A 32-bit hash of a list of integers (murmur3-style finaliser per element). */
function deriveSeed(...parts) {
  let h = 0x9e3779b9;
  for (const part of parts) {
    let k = Math.imul((part | 0) ^ Math.floor(part / 0x100000000), 0xcc9e2d51);
    k = Math.imul((k << 15) | (k >>> 17), 0x1b873593);
    h ^= k;
    h = Math.imul((h << 13) | (h >>> 19), 5) + 0xe6546b64;
  }
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  return (h ^ (h >>> 16)) >>> 0;
}

/** sfc32, a small fast generator with a 128-bit state, seeded from one integer. */
function createRandom(seed) {
  // The state lives in an Int32Array: in Chromium (V8 with pointer compression, 31-bit small
  // integers) a 32-bit value kept in a closure's variable is a new heap number at every store.
  const s = new Int32Array([deriveSeed(seed, 1), deriveSeed(seed, 2), deriveSeed(seed, 3), 1]);
  const uint32 = () => {
    const a = s[0];
    const b = s[1];
    const c = s[2];
    const d = s[3];
    const t = (((a + b) | 0) + d) | 0;
    s[3] = (d + 1) | 0;
    s[0] = b ^ (b >>> 9);
    s[1] = (c + (c << 3)) | 0;
    s[2] = (((c << 21) | (c >>> 11)) + t) | 0;
    return t >>> 0;
  };
  for (let i = 0; i < 12; i++) uint32();
  const next = () => uint32() / 4294967296;
  return {
    uint32,
    /** a float in [0, 1) */
    next,
    /** an integer in [0, n) */
    int: (n) => Math.floor(next() * n),
    /** an integer in [lo, hi] */
    between: (lo, hi) => lo + Math.floor(next() * (hi - lo + 1)),
  };
}

module.exports = { createRandom, deriveSeed };
