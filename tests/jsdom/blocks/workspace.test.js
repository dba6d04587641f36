'use strict';
const Blockly = require('./blockly');
const { astToWorkspace, workspaceToAst } = require('../../../blocks/convert');
const { randomProgram } = require('../../../lang/testing/random-ast');
const { examplePrograms, bare } = require('../../blocks/helpers');

function loadIntoBlockly(json) {
  const workspace = new Blockly.Workspace();
  Blockly.serialization.workspaces.load(json, workspace);
  return workspace;
}

function throughBlockly(ast) {
  const workspace = loadIntoBlockly(astToWorkspace(ast));
  const saved = Blockly.serialization.workspaces.save(workspace);
  workspace.dispose();
  return saved;
}

describe('converted programs in a real headless Blockly workspace', () => {
  test.each(examplePrograms().map((e) => [e.file, e]))('%s loads and serializes back to the same AST', (_f, { ast }) => {
    const back = workspaceToAst(throughBlockly(ast));
    expect(bare(back)).toEqual(bare(ast));
  });

  test('random programs load and serialize back to the same AST, ids included', () => {
    for (let seed = 1; seed <= 60; seed++) {
      const ast = randomProgram(seed, { maxDepth: 3, maxStatements: 4 });
      const direct = workspaceToAst(astToWorkspace(ast));
      const viaBlockly = workspaceToAst(throughBlockly(ast));
      if (JSON.stringify(viaBlockly) !== JSON.stringify(direct)) expect({ seed, ast: viaBlockly }).toEqual({ seed, ast: direct });
    }
  });

  test('the blocks Blockly builds are the ones the converter meant', () => {
    const { parse } = require('../../../lang');
    const workspace = loadIntoBlockly(astToWorkspace(parse('to avoid :angle\n right :angle\nend\nrepeat 3 [ifelse obstacle-ahead? [avoid 45] [forward]]')));
    const types = workspace.getAllBlocks(true).map((b) => b.type).sort();
    expect(types).toEqual(expect.arrayContaining(['evobot_program', 'evobot_repeat', 'evobot_ifelse', 'evobot_obstacle_ahead',
      'procedures_callnoreturn', 'procedures_defnoreturn', 'evobot_right_by', 'variables_get', 'evobot_forward']));
    const call = workspace.getAllBlocks(true).find((b) => b.type === 'procedures_callnoreturn');
    expect(call.getInput('ARG0').connection.targetBlock().getFieldValue('NUM')).toBe(45);
    expect(workspace.getVariableMap().getVariable('angle')).toBeTruthy();
  });
});
