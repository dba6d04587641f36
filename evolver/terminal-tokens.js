'use strict';
// A phenotype's tokens straight from its grammar's terminals, without writing and re-reading
// its whole text: each terminal is tokenized once, and a derivation's tokens are its terminals'
// tokens joined, wherever the tokenizer would cut the text at the join anyway. It does when
// whitespace is on either side of the join, or a bracket (always a token of its own) ends or
// starts there, except that '-' after ']' or ')' is the infix minus while at a token's start it
// may begin a negative number. Terminals that meet otherwise (`colour-ahead-` `cyan` `?` build
// one word) form a run whose joined text is tokenized as one piece (remembered: a grammar has
// few such runs). A ';' comment could run on past its terminal, and a terminal that does not
// tokenize alone makes the text fail too: for those `tokensOf` answers null, the text path's case.
const { tokenize, isSpace } = require('../lang/tokenizer');

const OPEN = new Set(['[', '(']);
const CLOSE = new Set([']', ')']);
const EOF = Object.freeze({ type: 'eof', text: 'end of program', line: 1, col: 1 });
const RUN_CACHE_LIMIT = 4096;

// Where a terminal may be cut from its neighbour, by the kind of its last and of the next one's
// first character: CUT[lastKind * 5 + firstKind] (see cutsCleanly).
const SPACE = 0;
const OPENING = 1;
const CLOSING = 2;
const MINUS = 3; // a first character only
const OTHER = 4;

function kindOf(ch) {
  if (isSpace(ch.charCodeAt(0))) return SPACE;
  if (OPEN.has(ch)) return OPENING;
  if (CLOSE.has(ch)) return CLOSING;
  return ch === '-' ? MINUS : OTHER;
}

function cutsCleanly(before, after) {
  if (isSpace(before.charCodeAt(0)) || isSpace(after.charCodeAt(0))) return true;
  if (OPEN.has(before) || OPEN.has(after) || CLOSE.has(after)) return true;
  return CLOSE.has(before) && after !== '-';
}

const SAMPLE = [' ', '[', ']', '-', 'a']; // a character of each kind, in kind order
const CUT = Uint8Array.from({ length: 25 }, (_, k) => (cutsCleanly(SAMPLE[Math.floor(k / 5)], SAMPLE[k % 5]) ? 1 : 0));

/** Tokens of a piece of text that starts and ends at clean cuts (without 'eof'), or null if it does not tokenize. */
function tokensOfPiece(text) {
  try {
    return tokenize(text).slice(0, -1);
  } catch (err) {
    if (err && err.userFacing) return null;
    throw err;
  }
}

/**
 * @param {string[]} terminals a grammar's terminal table (grammar.terminals)
 * @returns {{tokensOf: function(ArrayLike<number>): (Object[]|null)}} tokensOf takes the indices
 *   of a derivation's terminals, in order (mapGenome's `terminals`), and gives the token list
 *   `parseTokens` reads (token positions are those within each piece), or null.
 */
function createTerminalTokens(terminals) {
  const table = terminals.map((text) => ({
    text,
    tokens: text.includes(';') ? null : tokensOfPiece(text),
    comment: text.includes(';'),
    lastKind: text === '' ? 0 : kindOf(text[text.length - 1]) * 5,
    firstKind: text === '' ? 0 : kindOf(text[0]),
  }));
  const runs = new Map(); // joined text of a run → its tokens (or null)

  function runTokens(text) {
    let tokens = runs.get(text);
    if (tokens === undefined) {
      if (runs.size >= RUN_CACHE_LIMIT) runs.clear();
      tokens = tokensOfPiece(text);
      runs.set(text, tokens);
    }
    return tokens;
  }

  // The tokens being gathered, tokens[0 .. gathered); each answer is an exact copy, so the
  // gathering array keeps its room from one program to the next (no growth copies).
  const tokens = [];
  let gathered = 0;

  /** Adds the tokens of the run of terminals indices[from .. to) to `tokens`; false if it does not tokenize. */
  function addRun(indices, from, to, single) {
    let piece = single.tokens;
    if (to - from > 1) {
      let text = '';
      for (let k = from; k < to; k += 1) text += table[indices[k]].text;
      piece = runTokens(text);
    }
    if (piece === null) return false;
    for (let t = 0; t < piece.length; t += 1) tokens[gathered++] = piece[t];
    return true;
  }

  function tokensOf(indices) {
    gathered = 0;
    let from = -1; // the run since the last clean cut: indices[from .. k), its first entry `first`
    let first = null;
    let last = null;
    for (let k = 0; k < indices.length; k += 1) {
      const entry = table[indices[k]];
      if (entry.text === '') continue;
      if (entry.comment) return null;
      if (last !== null && CUT[last.lastKind + entry.firstKind] === 0) {
        last = entry;
        continue;
      }
      if (first !== null && !addRun(indices, from, k, first)) return null;
      from = k;
      first = entry;
      last = entry;
    }
    if (first !== null && !addRun(indices, from, indices.length, first)) return null;
    tokens[gathered++] = EOF;
    return tokens.slice(0, gathered);
  }
  return { tokensOf };
}

module.exports = { createTerminalTokens };
