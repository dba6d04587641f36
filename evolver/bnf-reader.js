'use strict';
// Reads PonyGE2-syntax BNF text into plain rules (names and symbol lists, with line/col).
// Resolving names and checking that rules can terminate is grammar.js's job.
//
// Syntax (docs/evolver.md): `<name> ::= alt | alt ...`; a body runs until the next `<x> ::=`;
// `#` outside quotes comments to the end of the line; '...' / "..." are literal text;
// `GE_RANGE:N` as a whole alternative means `0 | 1 | ... | N-1`; `\n`, `\t` are escapes.
const { GrammarError } = require('./errors');

// A name holds no '<': otherwise each '<' of a run of them would scan the rest of the text (quadratic).
const NONTERMINAL = /<[^<>|\s]+>/y;
const RULE_ARROW = /[ \t\r\n]*::=/y;
const GE_RANGE = /^GE_RANGE:(\S*)$/;
// GE_RANGE expands to one alternative per number: this many in all keeps a grammar's tables small
// (a codon picks among at most 2^codon-size alternatives anyway).
const MAX_RANGE_ALTERNATIVES = 100000;

/** Splits the text into tokens: nonterminal, arrow-headed rule name, bar, text, quoted. */
function tokenize(text, source) {
  const tokens = [];
  let line = 1;
  let col = 1;
  let i = 0;
  const advance = (n) => {
    for (let k = 0; k < n; k++, i++) {
      if (text[i] === '\n') { line++; col = 1; } else col++;
    }
  };
  const pushText = (value, at) => {
    const last = tokens[tokens.length - 1];
    if (last && last.kind === 'text') last.value += value;
    else tokens.push({ kind: 'text', value, line: at.line, col: at.col });
  };
  while (i < text.length) {
    const ch = text[i];
    const at = { line, col };
    if (ch === '#') {
      while (i < text.length && text[i] !== '\n') advance(1);
      continue;
    }
    if (ch === '|') {
      tokens.push({ kind: 'bar', line, col });
      advance(1);
      continue;
    }
    if (ch === '"' || ch === "'") {
      const end = text.indexOf(ch, i + 1);
      const newline = text.indexOf('\n', i + 1);
      if (end < 0 || (newline >= 0 && newline < end)) {
        throw new GrammarError(`unbalanced quote: ${ch} is not closed on this line`, { source, ...at });
      }
      tokens.push({ kind: 'quoted', value: unescape(text.slice(i + 1, end)), line, col });
      advance(end + 1 - i);
      continue;
    }
    if (ch === '<') {
      NONTERMINAL.lastIndex = i;
      const m = NONTERMINAL.exec(text);
      if (m) {
        RULE_ARROW.lastIndex = i + m[0].length;
        const arrow = RULE_ARROW.exec(text);
        tokens.push({ kind: arrow ? 'head' : 'nonterminal', name: m[0].slice(1, -1), line, col });
        advance(m[0].length + (arrow ? arrow[0].length : 0));
        continue;
      }
      // `<x` with no `>` is a non-terminal left open, not text ('<' before a digit or a space stays
      // literal, as in a comparison); quoting it is how to mean the text.
      const open = /^<([A-Za-z][^<>|\s]*)/.exec(text.slice(i, i + 200));
      if (open) {
        throw new GrammarError(`expected '>' to close the non-terminal <${open[1]} (to mean the text, quote it: '<${open[1]}')`,
          { source, ...at });
      }
    }
    if (ch === '\\' && (text[i + 1] === 'n' || text[i + 1] === 't')) {
      // An escape is literal text that trimming and line-joining must not touch.
      tokens.push({ kind: 'quoted', value: unescape(text.slice(i, i + 2)), line, col });
      advance(2);
      continue;
    }
    pushText(ch, at);
    advance(1);
  }
  return tokens;
}

function unescape(s) {
  return s.replace(/\\n/g, '\n').replace(/\\t/g, '\t');
}

/** Where a text token's first non-blank character is. */
function afterSpace({ value, line, col }) {
  const blank = /^\s*/.exec(value)[0];
  const lines = blank.split('\n');
  return lines.length === 1 ? { line, col: col + blank.length } : { line: line + lines.length - 1, col: lines[lines.length - 1].length + 1 };
}

/** One alternative's tokens → symbols: trimmed, adjacent text joined, GE_RANGE expanded. */
function buildAlternatives(pieces, source, budget) {
  // Trim unquoted whitespace at both ends; a run of unquoted whitespace that spans lines
  // (an alternative continued on the next line) counts as one space.
  const parts = pieces.map((p) => (p.kind === 'text'
    ? { ...p, value: p.value.replace(/[ \t\r]*\n\s*/g, ' ') } : p));
  if (parts.length && parts[0].kind === 'text') parts[0] = { ...parts[0], value: parts[0].value.trimStart() };
  const lastIdx = parts.length - 1;
  if (lastIdx >= 0 && parts[lastIdx].kind === 'text') parts[lastIdx] = { ...parts[lastIdx], value: parts[lastIdx].value.trimEnd() };
  const kept = parts.filter((p) => !(p.kind === 'text' && p.value === ''));
  if (kept.length === 0) return []; // whitespace-only alternative: dropped
  const loc = kept[0] === parts[0] && pieces[0].kind === 'text' ? afterSpace(pieces[0]) : { line: kept[0].line, col: kept[0].col };

  if (kept.length === 1 && kept[0].kind === 'text') {
    const range = GE_RANGE.exec(kept[0].value);
    if (range) {
      const n = Number(range[1]);
      if (!/^\d+$/.test(range[1]) || n < 1) {
        throw new GrammarError(`GE_RANGE needs a positive whole number, got '${range[1]}'`, { source, ...loc });
      }
      if (n > budget.range) {
        throw new GrammarError(`GE_RANGE:${range[1]} is too large: a grammar's ranges may add up to ${MAX_RANGE_ALTERNATIVES} numbers in all`, { source, ...loc });
      }
      budget.range -= n;
      return Array.from({ length: n }, (_, k) => ({ symbols: [{ terminal: String(k) }], loc }));
    }
  }
  const symbols = [];
  for (const p of kept) {
    if (p.kind === 'nonterminal') {
      symbols.push({ nonterminal: p.name, line: p.line, col: p.col });
    } else if (symbols.length && symbols[symbols.length - 1].terminal !== undefined) {
      symbols[symbols.length - 1].terminal += p.value;
    } else {
      symbols.push({ terminal: p.value });
    }
  }
  return [{ symbols, loc }];
}

/**
 * @param {string} text BNF source
 * @param {{source?: string}} options source names the file in error messages
 * @returns {{name, line, col, alternatives: {symbols: ({terminal}|{nonterminal,line,col})[], loc}[]}[]}
 */
function readBnf(text, { source } = {}) {
  if (typeof text !== 'string') throw new GrammarError('grammar text must be a string', { source });
  const tokens = tokenize(text, source);
  const rules = [];
  const seen = new Map();
  let current = null;
  let pieces = [];
  const budget = { range: MAX_RANGE_ALTERNATIVES };
  const closeAlternative = () => {
    // A loop, not push(...): a spread of a long GE_RANGE would overflow the stack.
    if (current) for (const alt of buildAlternatives(pieces, source, budget)) current.alternatives.push(alt);
    pieces = [];
  };
  for (const tok of tokens) {
    if (tok.kind === 'head') {
      closeAlternative();
      if (seen.has(tok.name)) {
        const first = seen.get(tok.name);
        throw new GrammarError(`rule <${tok.name}> is defined twice (first at line ${first.line}, col ${first.col})`,
          { source, line: tok.line, col: tok.col });
      }
      current = { name: tok.name, line: tok.line, col: tok.col, alternatives: [] };
      seen.set(tok.name, current);
      rules.push(current);
      continue;
    }
    if (!current) {
      if (tok.kind === 'text' && tok.value.trim() === '') continue;
      const firstChar = tok.kind === 'text' ? { line: tok.line, col: tok.col + tok.value.search(/\S/) } : tok;
      throw new GrammarError("expected a rule such as '<name> ::= ...' before any other text",
        { source, line: firstChar.line, col: firstChar.col });
    }
    if (tok.kind === 'bar') closeAlternative();
    else pieces.push(tok);
  }
  closeAlternative();
  if (rules.length === 0) throw new GrammarError("the grammar has no rules (expected '<name> ::= ...')", { source, line: 1, col: 1 });
  return rules;
}

module.exports = { readBnf };
