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

/** A deep copy without `loc` and `id`: what the program says, not where it came from. */
function bare(ast) {
  return JSON.parse(JSON.stringify(ast, (key, value) => (key === 'loc' || key === 'id' ? undefined : value)));
}

module.exports = { examplePrograms, bare };
