'use strict';
// Facts about a grammar's rules computed in time near-linear in the grammar's size, so a
// grammar of 10,000 rules is read as fast as one of ten (issue 15): the least value of a
// derivation per rule and alternative (its depth, its number of expansions), and which
// alternatives can lead back to their own rule.

/** A binary min-heap of [value, rule] pairs (stale entries are skipped by the caller). */
function createHeap() {
  const items = [];
  const less = (a, b) => items[a][0] < items[b][0];
  const swap = (a, b) => { [items[a], items[b]] = [items[b], items[a]]; };
  return {
    get size() { return items.length; },
    push(item) {
      items.push(item);
      for (let i = items.length - 1; i > 0;) {
        const parent = (i - 1) >> 1;
        if (!less(i, parent)) break;
        swap(i, parent);
        i = parent;
      }
    },
    pop() {
      const top = items[0];
      const last = items.pop();
      if (items.length) {
        items[0] = last;
        for (let i = 0; ;) {
          const l = 2 * i + 1;
          const r = l + 1;
          let m = i;
          if (l < items.length && less(l, m)) m = l;
          if (r < items.length && less(r, m)) m = r;
          if (m === i) break;
          swap(i, m);
          i = m;
        }
      }
      return top;
    },
  };
}

/**
 * The least value of a derivation rooted at each rule and each alternative, where an
 * alternative's value is `combine(values of its rule symbols)` and never less than any of
 * them (1 + max for depth, 1 + sum for size). Knuth's generalisation of Dijkstra: rules are
 * settled in order of value, each alternative is valued once all its rules are settled.
 * @param {{alts: number[][]}[]} rules symbols >= 0 are rule indices
 * @param {(values: number[]) => number} combine
 * @returns {{rule: number[], alt: number[][]}} Infinity where no derivation ends
 */
function leastValues(rules, combine) {
  const rule = rules.map(() => Infinity);
  const settled = rules.map(() => false);
  const waiting = rules.map((r) => r.alts.map((a) => a.filter((s) => s >= 0).length));
  const usedIn = rules.map(() => []); // rule → [owner rule, alternative] per occurrence
  const heap = createHeap();
  const value = (r, a) => combine(rules[r].alts[a].filter((s) => s >= 0).map((s) => rule[s]));
  const offer = (r, a) => {
    const v = value(r, a);
    if (v < rule[r]) { rule[r] = v; heap.push([v, r]); }
  };
  rules.forEach((r, i) => r.alts.forEach((symbols, a) => {
    for (const s of symbols) if (s >= 0) usedIn[s].push([i, a]);
    if (waiting[i][a] === 0) offer(i, a);
  }));
  while (heap.size) {
    const [v, r] = heap.pop();
    if (settled[r] || v !== rule[r]) continue;
    settled[r] = true;
    for (const [owner, a] of usedIn[r]) if (--waiting[owner][a] === 0 && !settled[owner]) offer(owner, a);
  }
  // With every rule's value final, each alternative's follows (Infinity where one of its rules never ends).
  return { rule, alt: rules.map((r, i) => r.alts.map((_, a) => value(i, a))) };
}

/** Per rule, per alternative: whether it can lead back to its rule (a symbol in the rule's strongly connected component). */
function recursiveAlternatives(rules) {
  // Tarjan's algorithm without recursion (a chain of 10,000 rules would overflow the stack).
  const n = rules.length;
  const index = new Array(n).fill(-1);
  const low = new Array(n).fill(0);
  const onStack = new Array(n).fill(false);
  const component = new Array(n).fill(-1);
  const successors = rules.map((r) => [...new Set(r.alts.flat().filter((s) => s >= 0))]);
  const stack = [];
  let counter = 0;
  let components = 0;
  for (let root = 0; root < n; root++) {
    if (index[root] >= 0) continue;
    const work = [[root, 0]];
    index[root] = low[root] = counter++;
    stack.push(root);
    onStack[root] = true;
    while (work.length) {
      const frame = work[work.length - 1];
      const [v, k] = frame;
      if (k < successors[v].length) {
        frame[1] += 1;
        const w = successors[v][k];
        if (index[w] < 0) {
          index[w] = low[w] = counter++;
          stack.push(w);
          onStack[w] = true;
          work.push([w, 0]);
        } else if (onStack[w]) low[v] = Math.min(low[v], index[w]);
        continue;
      }
      work.pop();
      if (work.length) { const parent = work[work.length - 1][0]; low[parent] = Math.min(low[parent], low[v]); }
      if (low[v] === index[v]) {
        let w;
        do { w = stack.pop(); onStack[w] = false; component[w] = components; } while (w !== v);
        components += 1;
      }
    }
  }
  // An edge i → s leads back to i exactly when s is in i's component (s reaches i).
  return rules.map((r, i) => r.alts.map((symbols) => symbols.some((s) => s >= 0 && component[s] === component[i])));
}

module.exports = { leastValues, recursiveAlternatives };
