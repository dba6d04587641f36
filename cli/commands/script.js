'use strict';
// `evobot script --workspace <file|-> [--json]`: the behaviour text of a Blockly workspace
// JSON (as the editor saves it). Problems name the block (its id and type).
const { parseOptions, UsageError } = require('../args');
const { print } = require('../../lang');
const { workspaceToAst } = require('../../blocks/convert');
const { readInput, parseJsonInput } = require('../../blocks/read-input-node');

const summary = 'the behaviour text of a Blockly workspace JSON';

const synopsis = 'evobot script --workspace <file|-> [--json]';
const OPTIONS = {
  workspace: { type: 'string', arg: 'file|-', help: 'a Blockly workspace JSON ('-': read it from stdin)' },
  json: { type: 'boolean', default: false, help: 'print {text, ast} as one JSON document' },
};

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.workspace) throw new UsageError('--workspace <file|-> is required');

  const { text, name } = await readInput(options.workspace, io, 'workspace');
  const workspace = parseJsonInput(text, name);
  let ast;
  try {
    ast = workspaceToAst(workspace);
  } catch (err) {
    if (err.userFacing) err.message = `${name}: ${err.message}`;
    throw err;
  }
  const script = print(ast);
  io.stdout(options.json ? JSON.stringify({ text: script, ast }) + '\n' : script);
  return 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
