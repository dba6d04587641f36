'use strict';
// Node-only: an arena from a built-in name or a JSON file on disk (the CLI's --arena).
const fs = require('fs');
const { getArena, builtInNames, parseArenaText } = require('./index');
const { fileProblem } = require('../../lang/file-problem');

function loadArena(nameOrFile) {
  if (builtInNames().includes(nameOrFile)) return getArena(nameOrFile);
  let text;
  try {
    text = fs.readFileSync(nameOrFile, 'utf8');
  } catch (err) {
    const why = fileProblem(err);
    const error = new Error(`arena '${nameOrFile}' is neither a built-in arena (${builtInNames().join(', ')}) nor a readable file: ${why}`);
    error.userFacing = true;
    throw error;
  }
  return parseArenaText(text, nameOrFile);
}

module.exports = { loadArena };
