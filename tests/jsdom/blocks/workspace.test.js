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

describe('colour shades that name no colour, as a beginner reads them', () => {
  const { parse, print } = require('../../../lang');
  const { nameColourNumbers } = require('../../../lang/colours');
  const { setLocale } = require('../../../blocks');
  const { swatchUri } = require('../../../blocks/icons');
  const { shadeRgb } = require('../../../blocks/colour-shade');
  afterEach(() => setLocale(Blockly, 'en'));

  const TEXT = 'ifelse colour-ahead? 57 [ left ] [ forward ]\nifelse colour-ahead? 52 [ right ] [ forward ]\nifelse colour-ahead? 55 [ left ] [ forward ]\n';
  const WORDS = { en: ['light green', 'dark green'], de: ['hellgrün', 'dunkelgrün'], fr: ['vert clair', 'vert foncé'] };

  test.each(Object.keys(WORDS))('in %s: a swatch and words, no number shown; the program keeps 57 and 52 to the digit', (language) => {
    setLocale(Blockly, language);
    const workspace = loadIntoBlockly(astToWorkspace(nameColourNumbers(parse(TEXT))));
    const shades = workspace.getAllBlocks(true).filter((b) => b.type === 'evobot_colour_shade');
    expect(shades.map((b) => b.getFieldValue('SHADE'))).toEqual(WORDS[language]);
    expect(shades.map((b) => b.getField('SWATCH').getValue())).toEqual([swatchUri(shadeRgb(57)), swatchUri(shadeRgb(52))]);
    for (const block of shades) expect(block.toString()).not.toMatch(/\d/);
    // 55 is green itself: the colour drop-down, as before.
    expect(workspace.getAllBlocks(true).filter((b) => b.type === 'evobot_colour_pick').map((b) => b.getFieldValue('COLOUR'))).toEqual(['green']);
    const saved = Blockly.serialization.workspaces.save(workspace);
    workspace.dispose();
    expect(print(workspaceToAst(saved))).toBe(TEXT.replace('colour-ahead? 55', 'colour-ahead? green'));
    // A file saved with them opens with them again, words and all.
    const reopened = loadIntoBlockly(JSON.parse(JSON.stringify(saved)));
    expect(reopened.getAllBlocks(true).filter((b) => b.type === 'evobot_colour_shade').map((b) => b.getFieldValue('SHADE'))).toEqual(WORDS[language]);
    reopened.dispose();
  });

  test('the shade block is no toolbox block and a damaged saved number is named', () => {
    const { toolboxBlockTypes } = require('../../../blocks');
    expect(toolboxBlockTypes('expert')).not.toContain('evobot_colour_shade');
    const json = astToWorkspace(nameColourNumbers(parse('if colour-ahead? 57 [ left ]')));
    const shade = JSON.stringify(json).replace('"number":57', '"number":"lots"');
    expect(() => workspaceToAst(JSON.parse(shade))).toThrow(/extraState\.number must be a colour number, got "lots"/);
  });
});
