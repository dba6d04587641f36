'use strict';
// What is wrong with text JSON.parse rejected, in a reader's words: where (line, col) and the
// parser's reason. V8 gives no position when the text simply stops ("Unexpected end of JSON
// input", a truncated file), so that case says it ends early and at which line. Pure: no DOM,
// no Node built-ins (used by the app's project files and by arena files). V8 quotes the input in
// some messages (`"..." is not valid JSON`): that quote is dropped and what is left made visible,
// so binary input never reaches a terminal through an error message.
const { visible } = require('./visible-text');

/** 1-based line and column of a character offset. */
function lineColOf(text, offset) {
  const before = text.slice(0, offset);
  const line = before.split('\n').length;
  return { line, col: offset - before.lastIndexOf('\n') };
}

/**
 * @param {string} text the text that failed to parse
 * @param {Error} err JSON.parse's SyntaxError
 * @returns {{line?: number, col?: number, reason: string, text: string}} `text` is the whole sentence,
 *   e.g. `not valid JSON (line 3, col 16: Expected ',' or '}' after property value)`
 */
function describeJsonError(text, err) {
  const reason = visible(err.message.replace(/ in JSON at position \d+.*$/s, '').replace(/^JSON\.parse: /, '')
    .replace(/, (\.\.\.)?".*"(\.\.\.)? is not valid JSON$/s, ''));
  const at = /position (\d+)/.exec(err.message);
  // A position at (or past) the last character is the same story as no position: the text stops too soon.
  const endsEarly = at ? Number(at[1]) >= text.trimEnd().length : /end of (JSON )?input|unexpected end/i.test(err.message);
  if (at && !endsEarly) {
    const { line, col } = lineColOf(text, Number(at[1]));
    return { line, col, reason, text: `not valid JSON (line ${line}, col ${col}: ${reason})` };
  }
  if (endsEarly) {
    if (text.trim() === '') return { reason: 'it is empty', text: 'not valid JSON: it is empty' };
    const lines = text.trimEnd().split('\n');
    const last = lines[lines.length - 1].trim();
    const shown = visible(last.length > 40 ? `${last.slice(0, 40)}…` : last);
    return { line: lines.length, reason: 'it ends early', text: `not valid JSON: it ends early (line ${lines.length}, after ${JSON.stringify(shown)})` };
  }
  return { reason, text: `not valid JSON (${reason})` };
}

module.exports = { describeJsonError, lineColOf };
