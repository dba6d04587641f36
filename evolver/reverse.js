'use strict';
// Reverse mapping: a genome that maps to a given program, so evolution can start from a
// child's own program. The program is parsed against the grammar (Earley, which copes with the
// left recursion and unit cycles GE grammars have) and the derivation's choices become codons.
//
// Matching is on normalised text: case, `_`/`-`, the optional `ROBOT::` prefix, `;` comments
// and whitespace do not matter (and, with `ignoreParens`, parentheses), because the program may
// come from the blocks' printer while the grammar spells words the thesis's way.
const { GrammarError } = require('./errors');

function normalise(text, ignoreParens) {
  const s = text.toLowerCase().replace(/_/g, '-').replace(/robot::/g, '');
  return ignoreParens ? s.replace(/[\s()]+/g, '') : s.replace(/\s+/g, '');
}

/** Earley recogniser over characters; terminals are normalised strings scanned whole. */
function buildChart(grammar, input, terms) {
  const { rules } = grammar;
  const nullable = nullableRules(grammar, terms);
  const chart = Array.from({ length: input.length + 1 }, () => ({ items: [], keys: new Set() }));
  const add = (pos, rule, alt, dot, origin) => {
    const key = `${rule},${alt},${dot},${origin}`;
    if (chart[pos].keys.has(key)) return;
    chart[pos].keys.add(key);
    chart[pos].items.push({ rule, alt, dot, origin });
  };
  rules[0].alts.forEach((_, a) => add(0, 0, a, 0, 0));
  for (let pos = 0; pos <= input.length; pos++) {
    const { items } = chart[pos];
    for (let n = 0; n < items.length; n++) {
      const { rule, alt, dot, origin } = items[n];
      const symbols = rules[rule].alts[alt];
      if (dot === symbols.length) { // complete: advance the items waiting for this rule
        for (const waiting of chart[origin].items) {
          const ws = rules[waiting.rule].alts[waiting.alt];
          if (ws[waiting.dot] === rule) add(pos, waiting.rule, waiting.alt, waiting.dot + 1, waiting.origin);
        }
        continue;
      }
      const sym = symbols[dot];
      if (sym >= 0) {
        rules[sym].alts.forEach((_, a) => add(pos, sym, a, 0, pos));
        if (nullable[sym]) add(pos, rule, alt, dot + 1, origin); // Aycock–Horspool
      } else {
        const t = terms[~sym];
        if (input.startsWith(t, pos)) add(pos + t.length, rule, alt, dot + 1, origin);
      }
    }
  }
  return chart;
}

function nullableRules(grammar, terms) {
  const nullable = grammar.rules.map(() => false);
  let changed = true;
  while (changed) {
    changed = false;
    grammar.rules.forEach((rule, i) => {
      if (!nullable[i] && rule.alts.some((alt) => alt.every((s) => (s >= 0 ? nullable[s] : terms[~s] === '')))) {
        nullable[i] = true;
        changed = true;
      }
    });
  }
  return nullable;
}

/**
 * Finds one derivation of `rule` spanning input[from, to) using the chart; returns a tree
 * {rule, alt, children} (children: subtrees for non-terminals, in order) or null.
 * `path` holds the (rule, from, to) spans being derived, to cut unit and nullable cycles.
 */
function derive(ctx, rule, from, to, path) {
  const key = `${rule},${from},${to}`;
  if (ctx.derived.has(key)) return ctx.derived.get(key);
  if (path.has(key)) { ctx.cycleCuts++; return null; }
  if (ctx.failed.has(key)) return null;
  const cutsBefore = ctx.cycleCuts;
  path.add(key);
  let found = null;
  for (const item of ctx.chart[to].items) {
    if (item.rule !== rule || item.origin !== from || item.dot !== ctx.grammar.rules[rule].alts[item.alt].length) continue;
    const children = splitAlternative(ctx, ctx.grammar.rules[rule].alts[item.alt], from, to, path);
    if (children) { found = { rule, alt: item.alt, children }; break; }
  }
  path.delete(key);
  if (found) ctx.derived.set(key, found);
  // A failure that met a cut cycle may succeed from another path, so only clean failures are remembered.
  else if (ctx.cycleCuts === cutsBefore) ctx.failed.add(key);
  return found;
}

/** Derives the symbols of one alternative over [from, to), right to left; null if impossible. */
function splitAlternative(ctx, symbols, from, to, path, k = symbols.length) {
  if (k === 0) return to === from ? [] : null;
  const sym = symbols[k - 1];
  if (sym < 0) {
    const t = ctx.terms[~sym];
    const start = to - t.length;
    if (start < from || !ctx.input.startsWith(t, start)) return null;
    return splitAlternative(ctx, symbols, from, start, path, k - 1);
  }
  for (let mid = to; mid >= from; mid--) {
    if (!hasCompleted(ctx, sym, mid, to)) continue;
    const left = splitAlternative(ctx, symbols, from, mid, path, k - 1);
    if (!left) continue;
    const subtree = derive(ctx, sym, mid, to, path);
    if (subtree) return [...left, subtree];
  }
  return null;
}

function hasCompleted(ctx, rule, from, to) {
  return ctx.grammar.rules[rule].alts.some((alt, a) => ctx.chart[to].keys.has(`${rule},${a},${alt.length},${from}`));
}

/** A codon in [minCodon, maxCodon] that selects `choice` of `n` (spread at random if given). */
function codonFor(choice, n, { minCodon, maxCodon, random }) {
  const kMin = Math.max(0, Math.ceil((minCodon - choice) / n));
  const kMax = Math.floor((maxCodon - choice) / n);
  if (kMin > kMax) return null;
  return choice + n * (random ? kMin + random.int(kMax - kMin + 1) : kMin);
}

/** The codons of a derivation tree in leftmost order (the order the mapper reads them). */
function treeToGenome(grammar, tree, options) {
  const genome = [];
  const visit = (node) => {
    const n = grammar.rules[node.rule].alts.length;
    if (n > 1 || options.consumeUnit) {
      const codon = codonFor(node.alt, n, options);
      if (codon === null) {
        throw new GrammarError(`no codon in [${options.minCodon}, ${options.maxCodon}] selects alternative ${node.alt + 1} of <${grammar.rules[node.rule].name}>`);
      }
      genome.push(codon);
    }
    node.children.forEach(visit);
  };
  visit(tree);
  return genome;
}

/**
 * @param {import('./grammar').Grammar} grammar
 * @param {string} program text the grammar can derive (formatting may differ, see above)
 * @param {{consumeUnit?, minCodon?, maxCodon?, random?, ignoreParens?}} options
 * @returns {number[]} a genome whose mapping derives the program
 */
function reverseMap(grammar, program, options = {}) {
  const opts = { consumeUnit: false, minCodon: 0, maxCodon: 255, ignoreParens: false, ...options };
  const text = program.replace(/;[^\n]*/g, '');
  const input = normalise(text, opts.ignoreParens);
  const terms = grammar.terminals.map((t) => normalise(t, opts.ignoreParens));
  const chart = buildChart(grammar, input, terms);
  const ctx = { grammar, input, terms, chart, failed: new Set(), derived: new Map(), cycleCuts: 0 };
  const tree = derive(ctx, 0, 0, input.length, new Set());
  if (!tree) {
    const reached = furthestPosition(chart);
    const where = reached === 0 ? 'its very start does not match' : `it stops matching after '${input.slice(Math.max(0, reached - 30), reached)}'`;
    throw new GrammarError(`the grammar${grammar.source ? ` ${grammar.source}` : ''} cannot derive this program: ${where} (spaces, case and ROBOT:: are ignored)`);
  }
  return treeToGenome(grammar, tree, opts);
}

function furthestPosition(chart) {
  for (let pos = chart.length - 1; pos >= 0; pos--) if (chart[pos].items.length) return pos;
  return 0;
}

module.exports = { reverseMap, treeToGenome, codonFor, normalise };
