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
  const rows = a.length + 1;
  const cols = b.length + 1;
  const d = Array.from({ length: rows }, (_, i) => {
    const row = new Array(cols).fill(0);
    row[0] = i;
    return row;
  });
  for (let j = 0; j < cols; j++) d[0][j] = j;
  for (let i = 1; i < rows; i++) {
    for (let j = 1; j < cols; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      d[i][j] = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) {
        d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[rows - 1][cols - 1];
}

/** The known word closest to `word`, or null when nothing is close enough to be a likely typo. */
function closestWord(word, known) {
  let best = null;
  let bestDistance = Infinity;
  for (const candidate of known) {
    const distance = editDistance(word, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  const allowed = Math.max(1, Math.floor(word.length / 3));
  return bestDistance <= allowed ? best : null;
}

module.exports = { memoize, canonicalWord, editDistance, closestWord };
