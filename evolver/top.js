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

/** A stable short key for a visit grid (FNV-1a over the counts). */
function visitsKey(visits) {
  let h = 0x811c9dc5;
  const counts = visits.counts;
  for (let i = 0; i < counts.length; i++) {
    h ^= counts[i];
    h = Math.imul(h, 0x01000193);
  }
  return `${visits.width}x${visits.height}:${(h >>> 0).toString(36)}`;
}

module.exports = { createTopCollector, visitsKey };
