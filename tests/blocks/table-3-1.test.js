'use strict';
// Thesis Table 3.1's words as blocks: expert-level blocks in their categories, a round trip
// through the workspace, and the expert toolbox grammar leaving terminate and error? out.
const { astToWorkspace, workspaceToAst } = require('../../blocks/convert');
const { toolboxBlockTypes } = require('../../blocks/toolbox');
const { levelGrammar } = require('../../blocks/level-grammar');
const { blockDefinitions } = require('../../blocks');
const { parse, print } = require('../../lang');
const { bare } = require('./helpers');

const NEW_BLOCKS = ['evobot_heading', 'evobot_tacho', 'evobot_error', 'evobot_terminate'];

test('the blocks are offered at the expert level only', () => {
  const expert = toolboxBlockTypes('expert');
  const beginner = toolboxBlockTypes('beginner');
  for (const type of NEW_BLOCKS) {
    expect([type, expert.includes(type), beginner.includes(type)]).toEqual([type, true, false]);
  }
});

test('reporters have the right shape: numbers round, error? a condition, terminate a statement', () => {
  const byType = new Map(blockDefinitions().map((d) => [d.type, d]));
  expect(byType.get('evobot_heading').output).toBe('Number');
  expect(byType.get('evobot_tacho').output).toBe('Number');
  expect(byType.get('evobot_error').output).toBe('Boolean');
  expect(byType.get('evobot_terminate')).toMatchObject({ previousStatement: null, nextStatement: null });
  expect(byType.get('evobot_terminate').style).toBe('evobot_control');
});

test('a program using them converts to blocks and back unchanged', () => {
  const ast = parse('ifelse error? [ terminate ] [ if heading > 90 and tacho < 500 [ left 30 ] ]\nforward\nROBOT::TERMINATE');
  const back = workspaceToAst(JSON.parse(JSON.stringify(astToWorkspace(ast))));
  expect(bare(back)).toEqual(bare(ast));
  expect(print(back)).toBe(print(parse('ifelse error? [ terminate ] [ if heading > 90 and tacho < 500 [ left 30 ] ] forward terminate')));
  expect(print(back)).toMatch(/^ifelse error\? \[/);
});

test('the expert toolbox grammar offers neither terminate nor error?, and no number reporter as a test', () => {
  const { text } = levelGrammar('expert');
  expect(text).toMatch(/forward/);
  expect(text).not.toMatch(/terminate|error\?|heading|tacho/);
});
