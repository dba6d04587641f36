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

function cutsCleanly(before, after) {
  if (isSpace(before.charCodeAt(0)) || isSpace(after.charCodeAt(0))) return true;
  if (OPEN.has(before) || OPEN.has(after) || CLOSE.has(after)) return true;
  return CLOSE.has(before) && after !== '-';
}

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
    first: text[0],
    last: text[text.length - 1],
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

  function tokensOf(indices) {
    const tokens = [];
    let run = null; // the entries since the last clean cut
    let runText = '';
    const flush = () => {
      const piece = run.length === 1 ? run[0].tokens : runTokens(runText);
      if (piece === null) return false;
      for (const token of piece) tokens.push(token);
      return true;
    };
    for (let k = 0; k < indices.length; k += 1) {
      const entry = table[indices[k]];
      if (entry.text === '') continue;
      if (entry.comment) return null;
      if (run !== null && !cutsCleanly(run[run.length - 1].last, entry.first)) {
        run.push(entry);
        runText += entry.text;
        continue;
      }
      if (run !== null && !flush()) return null;
      run = [entry];
      runText = entry.text;
    }
    if (run !== null && !flush()) return null;
    tokens.push(EOF);
    return tokens;
  }
  return { tokensOf };
}

module.exports = { createTerminalTokens };
