'use strict';
// Shared by the blocks tests: the example programs, and ASTs compared without positions or ids.
const fs = require('fs');
const path = require('path');
const { parse } = require('../../lang');

const EXAMPLES_DIR = path.join(__dirname, '../../examples');

function examplePrograms() {
  return fs.readdirSync(EXAMPLES_DIR).filter((f) => f.endsWith('.txt')).sort().map((file) => {
    const text = fs.readFileSync(path.join(EXAMPLES_DIR, file), 'utf8');
    return { file, text, ast: parse(text, { source: file }) };
  });
}

// Where a node came from (text position, file name, block id), not what the program says.
const ORIGIN_KEYS = new Set(['loc', 'source', 'id']);

/** A deep copy without `loc`, `source` and `id`: what the program says. */
function bare(ast) {
  return JSON.parse(JSON.stringify(ast, (key, value) => (ORIGIN_KEYS.has(key) ? undefined : value)));
}

module.exports = { examplePrograms, bare };
