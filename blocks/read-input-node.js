'use strict';
// Node-only: reads a CLI input named by a path or '-' (stdin), failing with a clear,
// user-facing message rather than a stack trace.
const fs = require('fs');
const { describeJsonError } = require('../lang/json-problem');
const { fileProblem } = require('../lang/file-problem');

function userError(message) {
  const err = new Error(message);
  err.userFacing = true;
  return err;
}

/** {text, name} of a file or of stdin ('-'); `what` names the input in messages. */
async function readInput(source, io, what) {
  if (source === '-') return { text: await io.readStdin(), name: '<stdin>' };
  try {
    return { text: fs.readFileSync(source, 'utf8'), name: source };
  } catch (err) {
    throw userError(`cannot read ${what} file '${source}': ${fileProblem(err)}`);
  }
}

/** Parses JSON text, naming the input and the line and column of a syntax error. */
function parseJsonInput(text, name) {
  try {
    return JSON.parse(text);
  } catch (err) {
    throw userError(`${name}: ${describeJsonError(text, err).text}`);
  }
}

module.exports = { readInput, parseJsonInput, userError };
