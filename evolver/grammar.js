'use strict';
// A grammar ready for mapping: rules resolved to indices, terminals interned, and the facts
// the mapper, initialisation and `grammar check` need (min depth, recursion, reachability).
// Built from BNF text (parseGrammar) or from a plain object (grammarFromObject), e.g. one the
// app generates from the blocks in its toolbox.
const { readBnf } = require('./bnf-reader');
const { GrammarError } = require('./errors');
const { leastValues, recursiveAlternatives } = require('./grammar-facts');
const { MAX_EXPANSIONS } = require('./mapper');

/**
 * @typedef {Object} Grammar
 * @property {string} [source]
 * @property {{name, line, col, alts: number[][], altLocs: ({line, col}|null)[], minDepth: number, recursive: boolean}[]} rules
 *   rules[0] is the start rule. In `alts`, a symbol >= 0 is a rule index, a symbol < 0 is the
 *   terminal `terminals[~symbol]`.
 * @property {string[]} terminals
 * @property {Map<string, number>} index rule name → rule index
 * @property {number[][]} altDepth per rule, per alternative: min depth of a tree rooted there
 * @property {boolean[][]} altRecursive per rule, per alternative: can it lead back to its rule
 */

/** Resolves names and computes derived facts; returns {grammar, problems} without throwing. */
function assemble(rawRules, source) {
  const problems = [];
  const index = new Map(rawRules.map((r, i) => [r.name, i]));
  const terminals = [];
  const terminalIndex = new Map();
  const intern = (text) => {
    if (!terminalIndex.has(text)) { terminalIndex.set(text, terminals.length); terminals.push(text); }
    return ~terminalIndex.get(text);
  };
  const rules = rawRules.map((raw) => {
    if (raw.alternatives.length === 0) {
      problems.push(problem('error', `rule <${raw.name}> has no alternatives`, raw));
    }
    const alts = raw.alternatives.map((alt) => alt.symbols.map((sym) => {
      if (sym.terminal !== undefined) return intern(sym.terminal);
      if (!index.has(sym.nonterminal)) {
        problems.push(problem('error', `undefined non-terminal <${sym.nonterminal}>`, sym.line ? sym : raw));
        return intern(`<${sym.nonterminal}>`); // keeps the table consistent; the grammar is rejected anyway
      }
      return index.get(sym.nonterminal);
    }));
    // Where each alternative was written (BNF text only), so `grammar check` can point at a production.
    const altLocs = raw.alternatives.map((alt) => alt.loc || null);
    return { name: raw.name, line: raw.line, col: raw.col, alts, altLocs, minDepth: Infinity, recursive: false };
  });
  const grammar = { source, rules, terminals, index, altDepth: [], altRecursive: [] };
  computeDepths(grammar);
  computeRecursion(grammar);
  for (const rule of rules) {
    if (rule.alts.length > 0 && rule.minDepth === Infinity) {
      problems.push(problem('error', `<${rule.name}> can never derive a string of terminals (every alternative recurses forever)`, rule));
    }
  }
  const smallest = rules.length && rules[0].minDepth < Infinity ? smallestDerivation(grammar) : 0;
  if (smallest > MAX_EXPANSIONS) {
    problems.push(problem('error', `every derivation of <${rules[0].name}> takes more than ${MAX_EXPANSIONS} expansions (do its rules double each level?), so no genome can map to a program`, rules[0]));
  }
  const reachable = reachableFrom(grammar, 0);
  rules.forEach((rule, i) => {
    if (!reachable.has(i)) problems.push(problem('warning', `<${rule.name}> is unreachable from the start rule <${rules[0].name}>`, rule));
  });
  return { grammar, problems };
}

function problem(severity, message, where) {
  return { severity, message, line: where.line, col: where.col };
}

/** Min derivation depth per rule and per alternative (Infinity = never ends). */
function computeDepths(grammar) {
  const depths = leastValues(grammar.rules, (values) => 1 + values.reduce((m, v) => Math.max(m, v), 0));
  grammar.rules.forEach((rule, i) => { rule.minDepth = depths.rule[i]; });
  grammar.altDepth = depths.alt;
}

/** The fewest expansions any derivation of the start rule takes (capped just past the mapper's bound). */
function smallestDerivation(grammar) {
  const cap = MAX_EXPANSIONS + 1;
  return leastValues(grammar.rules, (values) => Math.min(cap, 1 + values.reduce((sum, v) => sum + v, 0))).rule[0];
}

function reachableFrom(grammar, start) {
  const seen = new Set([start]);
  const stack = [start];
  while (stack.length) {
    for (const alt of grammar.rules[stack.pop()].alts) {
      for (const s of alt) if (s >= 0 && !seen.has(s)) { seen.add(s); stack.push(s); }
    }
  }
  return seen;
}

function computeRecursion(grammar) {
  grammar.altRecursive = recursiveAlternatives(grammar.rules);
  grammar.rules.forEach((rule, i) => { rule.recursive = grammar.altRecursive[i].some(Boolean); });
}

function firstError(problems, source) {
  const err = problems.find((p) => p.severity === 'error');
  if (err) throw new GrammarError(err.message, { source, line: err.line, col: err.col });
}

/**
 * Reads BNF text; problems (errors and warnings) are reported, not thrown. For `grammar check`.
 * Syntax errors (a quote not closed, a rule defined twice) still throw GrammarError.
 */
function analyseGrammarText(text, { source } = {}) {
  return assemble(readBnf(text, { source }), source);
}

/** @returns {Grammar} or throws GrammarError naming the line and column. */
function parseGrammar(text, { source } = {}) {
  const { grammar, problems } = analyseGrammarText(text, { source });
  firstError(problems, source);
  return grammar;
}

/**
 * A grammar from a plain object: `{start?: name, rules: {name: alternatives}}` where each
 * alternative is a string in which `<x>` names a rule and everything else is literal text,
 * or an array of `{terminal: text}` / `{nonterminal: name}`. The start rule is `start` or the
 * first key.
 */
function grammarFromObject(spec, { source = 'grammar object' } = {}) {
  if (!spec || typeof spec.rules !== 'object' || spec.rules === null || Array.isArray(spec.rules)) {
    throw new GrammarError("expected an object {rules: {name: [alternatives]}}", { source });
  }
  const names = Object.keys(spec.rules);
  const start = spec.start === undefined ? names[0] : spec.start;
  if (!names.includes(start)) throw new GrammarError(`start rule <${start}> is not among the rules`, { source });
  const ordered = [start, ...names.filter((n) => n !== start)];
  const rawRules = ordered.map((name) => {
    const alternatives = spec.rules[name];
    if (!Array.isArray(alternatives)) throw new GrammarError(`rules.${name}: expected an array of alternatives`, { source });
    return { name, alternatives: alternatives.map((alt, k) => ({ symbols: objectAlternative(alt, `rules.${name}[${k}]`, source) })) };
  });
  const { grammar, problems } = assemble(rawRules, source);
  firstError(problems, source);
  return grammar;
}

function objectAlternative(alt, path, source) {
  if (typeof alt === 'string') {
    return alt.split(/(<[^>|\s]+>)/).filter((part) => part !== '')
      .map((part) => (/^<[^>|\s]+>$/.test(part) ? { nonterminal: part.slice(1, -1) } : { terminal: part }));
  }
  if (Array.isArray(alt)) {
    return alt.map((sym, k) => {
      if (sym && typeof sym.terminal === 'string') return { terminal: sym.terminal };
      if (sym && typeof sym.nonterminal === 'string') return { nonterminal: sym.nonterminal };
      throw new GrammarError(`${path}[${k}]: expected {terminal: text} or {nonterminal: name}`, { source });
    });
  }
  throw new GrammarError(`${path}: expected a string or an array of symbols`, { source });
}

/** The grammar as BNF text (quoted terminals), so an object-built grammar can be saved. */
function grammarToBnf(grammar) {
  const quote = (t) => (t.includes("'") ? `"${t}"` : `'${t}'`).replace(/\n/g, '\\n').replace(/\t/g, '\\t');
  return grammar.rules.map((rule) => `<${rule.name}> ::= ${rule.alts.map((alt) => alt
    .map((s) => (s >= 0 ? `<${grammar.rules[s].name}>` : quote(grammar.terminals[~s]))).join('')).join(' | ')}`).join('\n') + '\n';
}

module.exports = { parseGrammar, analyseGrammarText, grammarFromObject, grammarToBnf };
