'use strict';
// The top-N distinct behaviours seen during a search (the thesis's gallery of exported views).
// Two programs are the same behaviour when their episodes leave the same visit grid (`key`);
// each behaviour keeps its fittest program, the shortest one on ties.

function createTopCollector(size) {
  const byKey = new Map();
  let worst = -Infinity;
  const better = (a, b) => a.fitness > b.fitness || (a.fitness === b.fitness && a.phenotype.length < b.phenotype.length);

  function offer(entry) {
    if (size === 0) return;
    const key = entry.key === undefined ? entry.phenotype : entry.key;
    const held = byKey.get(key);
    if (held) {
      if (better(entry, held)) byKey.set(key, { ...entry, key });
      return;
    }
    if (byKey.size >= size && entry.fitness <= worst) return;
    byKey.set(key, { ...entry, key });
    if (byKey.size > size) {
      const drop = list()[size];
      byKey.delete(drop.key);
    }
    worst = byKey.size >= size ? list()[byKey.size - 1].fitness : -Infinity;
  }

  function list() {
    return [...byKey.values()].sort((a, b) => (better(a, b) ? -1 : better(b, a) ? 1 : 0));
  }

  return { offer, list };
}

const FNV_PRIME = 0x01000193;
// FNV_PRIME^k mod 2^32: a run of k zero counts only multiplies the hash by the prime k times
// (xor with 0 changes nothing), which is one multiplication by its power.
let primePowers = Int32Array.of(1);

function primePower(k) {
  if (k >= primePowers.length) {
    const powers = new Int32Array(Math.max(k + 1, primePowers.length * 2));
    powers.set(primePowers);
    for (let j = primePowers.length; j < powers.length; j++) powers[j] = Math.imul(powers[j - 1], FNV_PRIME);
    primePowers = powers;
  }
  return primePowers[k];
}

/**
 * A stable short key for a visit grid (FNV-1a over the counts). A robot visits few of a grid's
 * cells, so each run of unvisited cells is folded in with one multiplication: the same hash.
 */
function visitsKey(visits) {
  let h = 0x811c9dc5;
  const counts = visits.counts;
  let zeros = 0;
  for (let i = 0; i < counts.length; i++) {
    const c = counts[i];
    if (c === 0) {
      zeros++;
      continue;
    }
    if (zeros > 0) {
      h = Math.imul(h, primePower(zeros));
      zeros = 0;
    }
    h ^= c;
    h = Math.imul(h, FNV_PRIME);
  }
  if (zeros > 0) h = Math.imul(h, primePower(zeros));
  return `${visits.width}x${visits.height}:${(h >>> 0).toString(36)}`;
}

module.exports = { createTopCollector, visitsKey };
