'use strict';
// The shape a workspace JSON must have before its blocks are read (Blockly's serialization
// format): a hand-edited or damaged file gets a message with the JSON path of the first
// thing wrong, never a TypeError from deep inside the converter.

function isObject(value) {
  return value !== null && typeof value === 'object' && !Array.isArray(value);
}

function shapeError(path, detail) {
  const err = new Error(`workspace JSON${path ? ` at ${path}` : ''}: ${detail}`);
  err.name = 'BlocksError';
  err.userFacing = true;
  err.path = path;
  return err;
}

function checkBlockObject(block, path) {
  if (!isObject(block) || typeof block.type !== 'string' || block.type === '') {
    throw shapeError(path, 'expected a block (an object with a "type" string)');
  }
  if (block.id !== undefined && typeof block.id !== 'string') throw shapeError(`${path}.id`, 'a block id must be a string');
  for (const key of ['fields', 'inputs']) {
    if (block[key] !== undefined && !isObject(block[key])) throw shapeError(`${path}.${key}`, 'expected an object');
  }
}

/** Checks one stack: a block and every block after it (iteratively: phenotypes can be long). */
function checkStack(first, path) {
  let block = first;
  let at = path;
  for (;;) {
    checkBlockObject(block, at);
    for (const [name, input] of Object.entries(block.inputs || {})) {
      const inputPath = `${at}.inputs.${name}`;
      if (!isObject(input)) throw shapeError(inputPath, 'expected an input object ({block} or {shadow})');
      for (const key of ['shadow', 'block']) if (input[key] !== undefined) checkStack(input[key], `${inputPath}.${key}`);
    }
    if (block.next === undefined) return;
    if (!isObject(block.next)) throw shapeError(`${at}.next`, 'expected an object ({block})');
    if (block.next.block === undefined) return;
    block = block.next.block;
    at = `${at}.next.block`;
  }
}

/** Throws a user-facing error naming the JSON path when `workspace` is not a workspace JSON. */
function checkWorkspaceShape(workspace) {
  if (!isObject(workspace)) throw shapeError('', 'expected a workspace JSON object (as Blockly.serialization.workspaces.save makes)');
  if (workspace.variables !== undefined) {
    if (!Array.isArray(workspace.variables)) throw shapeError('variables', 'expected a list of variables');
    // Index loops, not forEach: a hole in a list is an error too, not something to skip.
    for (let i = 0; i < workspace.variables.length; i++) {
      const v = workspace.variables[i];
      if (!isObject(v) || typeof v.id !== 'string' || typeof v.name !== 'string') {
        throw shapeError(`variables[${i}]`, 'expected a variable {"name": …, "id": …} with string name and id');
      }
    }
  }
  if (workspace.blocks === undefined) return;
  if (!isObject(workspace.blocks)) throw shapeError('blocks', 'expected an object {"blocks": […]}');
  const tops = workspace.blocks.blocks;
  if (tops === undefined) return;
  if (!Array.isArray(tops)) throw shapeError('blocks.blocks', 'expected a list of blocks');
  for (let i = 0; i < tops.length; i++) checkStack(tops[i], `blocks.blocks[${i}]`);
}

module.exports = { checkWorkspaceShape };
