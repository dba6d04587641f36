'use strict';
// The words a program uses, in the blocks' vocabulary (blocks' wordForBlockType): `forward`,
// `obstacle-ahead?`, `ifelse`, `repeat`, `set`, `to`, `+`… A lesson's "uses a block" check and a
// challenge's allowed blocks are said in these words, so a teacher never needs a block type.
// Pure: no DOM, no Node built-ins.

const STATEMENT_WORDS = { If: 'if', IfElse: 'ifelse', Repeat: 'repeat', Forever: 'forever', While: 'while', Set: 'set' };
// Literals and names come with the blocks that need them, so they are never "used" on their own.
const LITERALS = new Set(['Number', 'Bool', 'Colour', 'Var', 'Call']);

function wordOfNode(node) {
  switch (node.type) {
    case 'Action': case 'Sensor': return node.name;
    case 'Binary': return node.op;
    case 'Not': return 'not';
    case 'Random': return 'random';
    case 'Procedure': return 'to';
    default: return STATEMENT_WORDS[node.type] || null;
  }
}

/** Every word of the program (a Program AST), each once. */
function programWords(program) {
  const words = new Set();
  const visit = (value) => {
    if (Array.isArray(value)) {
      value.forEach(visit);
      return;
    }
    if (!value || typeof value !== 'object' || typeof value.type !== 'string') return;
    if (!LITERALS.has(value.type)) {
      const word = wordOfNode(value);
      if (word) words.add(word);
    }
    for (const [key, child] of Object.entries(value)) if (key !== 'loc') visit(child);
  };
  visit(program.body);
  visit(program.procedures);
  return words;
}

module.exports = { programWords };
