'use strict';
// Spelling rules for words: the thesis writes ROBOT::OBSTACLE_AHEAD? and robot::obstacle-ahead?
// for the same word, and PDF copies turn '-' into dashes. All of them mean one canonical word.

const ROBOT_PREFIX = /^robot::/;
const DASHES = /[_\u2010-\u2015\u2212]/g; // underscore, hyphen/en/em dashes, minus sign

/**
 * Remembers fn(word) for up to `limit` distinct words (the evolver parses thousands of
 * phenotypes a second, all from one small vocabulary).
 */
function memoize(fn, limit = 4096) {
  const cache = new Map();
  return (word) => {
    let value = cache.get(word);
    if (value === undefined && !cache.has(word)) {
      if (cache.size >= limit) cache.clear();
      value = fn(word);
      cache.set(word, value);
    }
    return value;
  };
}

/** Canonical form of a word: lower case, '-' for any dash or underscore, no `ROBOT::` prefix. */
const canonicalWord = memoize((raw) => raw.toLowerCase().replace(DASHES, '-').replace(ROBOT_PREFIX, ''));

/** Edit distance (insert, delete, substitute, swap two neighbours), for "did you mean" hints. */
function editDistance(a, b) {
  // Three rolling rows: the swap rule looks two rows back.
  let before = new Int32Array(b.length + 1);
  let previous = Int32Array.from({ length: b.length + 1 }, (_, j) => j);
  let current = new Int32Array(b.length + 1);
  for (let i = 1; i <= a.length; i++) {
    current[0] = i;
    for (let j = 1; j <= b.length; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let d = Math.min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) d = Math.min(d, before[j - 2] + 1);
      current[j] = d;
    }
    [before, previous, current] = [previous, current, before];
  }
  return previous[b.length];
}

// Hints are for typed words: a longer one gets none, so a hint costs at most 64² per known word
// (1,000 procedure names of a thousand letters each would otherwise take seconds).
const MAX_HINT_LENGTH = 64;

/** The known word closest to `word`, or null when nothing is close enough to be a likely typo. */
function closestWord(word, known) {
  if (word.length > MAX_HINT_LENGTH) return null;
  const allowed = Math.max(1, Math.floor(word.length / 3));
  let best = null;
  let bestDistance = allowed + 1;
  for (const candidate of known) {
    if (Math.abs(candidate.length - word.length) >= bestDistance) continue; // cannot be closer
    const distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

module.exports = { memoize, canonicalWord, editDistance, closestWord };
