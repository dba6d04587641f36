'use strict';
// The blocks' entry point for the app: registers our block definitions with a Blockly
// instance, builds the toolbox and inject options, and wires the dynamic categories.
// Only the functions that take `Blockly` touch it; everything else is plain JSON.
const { defineAngleField } = require('./angle-field');
const { defineColourNameExtension } = require('./colour-name');
const { defineColourShadeState } = require('./colour-shade');
const { toolbox, toolboxBlockTypes, LEVELS } = require('./toolbox');
const { themeDefinition } = require('./theme');
const { LOCALES, setLocale, ourMessages } = require('./messages');
const { blockDefinitions, wordForBlockType, primitiveBlock } = require('./records');
const { astToWorkspace, workspaceToAst, BlocksError } = require('./convert');
const { searchBlockTypes, findBlocksInWorkspace } = require('./search');
const { explainProblem } = require('./problems');

/**
 * Registers every block of ours with Blockly; later calls do nothing. Labels need no
 * redefinition per language: Blockly resolves %{BKY_…} each time it makes a block.
 */
function defineBlocks(Blockly) {
  defineAngleField(Blockly);
  defineColourNameExtension(Blockly);
  defineColourShadeState(Blockly);
  const missing = blockDefinitions().filter((def) => !Blockly.Blocks[def.type]);
  if (missing.length) Blockly.common.defineBlocksWithJsonArray(missing);
}

/**
 * The options for Blockly.inject: offline (no sounds, `media` served locally), zelos
 * renderer, our theme, the toolbox for `level`.
 */
function injectOptions({ locale = 'en', level = 'beginner', highContrast = false, media = 'media/' } = {}) {
  if (!LOCALES.includes(locale)) throw new Error(`unsupported language '${locale}' (expected one of ${LOCALES.join(', ')})`);
  return {
    toolbox: toolbox({ level, locale }),
    theme: themeDefinition({ highContrast }),
    renderer: 'zelos',
    media,
    sounds: false,
    // No trash can: at 1024 px it sat on a long program's blocks. A block dragged to the toolbox is
    // deleted, and the IDE's Undo button over the workspace brings it back (app/renderer/undo-buttons.js).
    trashcan: false,
    // No zoom controls inside the workspace: the IDE has its zoom buttons over it (app/renderer/zoom-buttons.js).
    zoom: { controls: false, wheel: true, startScale: 0.9, maxScale: 2.5, minScale: 0.4 },
    move: { scrollbars: true, drag: true, wheel: false },
    // One program block: the toolbox greys it out while one is on the workspace.
    maxInstances: { evobot_program: 1 },
  };
}

/** The flyout of the variables category: a "create variable" button, then set/get per variable. */
function variablesFlyout(Blockly, workspace) {
  const items = [{ kind: 'button', text: '%{BKY_NEW_VARIABLE}', callbackkey: 'EVOBOT_CREATE_VARIABLE' }];
  const variables = workspace.getVariableMap().getAllVariables()
    .slice().sort((a, b) => a.getName().localeCompare(b.getName()));
  if (variables.length) {
    items.push({ kind: 'block', type: 'variables_set', fields: { VAR: { id: variables[0].getId() } }, inputs: { VALUE: { shadow: { type: 'math_number', fields: { NUM: 0 } } } } });
    for (const variable of variables) items.push({ kind: 'block', type: 'variables_get', fields: { VAR: { id: variable.getId() } } });
  }
  return items;
}

/** The flyout of the procedures category: a new definition, then a call block per definition. */
function proceduresFlyout(Blockly, workspace) {
  const items = [{ kind: 'block', type: 'procedures_defnoreturn', fields: { NAME: Blockly.Msg.PROCEDURES_DEFNORETURN_PROCEDURE } }];
  const [withoutResult] = Blockly.Procedures.allProcedures(workspace);
  for (const [name, params] of withoutResult) {
    items.push({ kind: 'block', type: 'procedures_callnoreturn', extraState: { name, params } });
  }
  return items;
}

/** Call once after Blockly.inject: fills the toolbox's variables and procedures categories. */
function setupWorkspace(Blockly, workspace) {
  workspace.registerToolboxCategoryCallback('EVOBOT_VARIABLES', (ws) => variablesFlyout(Blockly, ws));
  workspace.registerToolboxCategoryCallback('EVOBOT_PROCEDURES', (ws) => proceduresFlyout(Blockly, ws));
  workspace.registerButtonCallback('EVOBOT_CREATE_VARIABLE', (button) => {
    Blockly.Variables.createVariableButtonHandler(button.getTargetWorkspace());
  });
}

/**
 * Switches a live workspace to another language: Blockly's and our messages, then the
 * blocks reloaded (labels are fixed when a block is made) and the toolbox rebuilt.
 */
function switchLanguage(Blockly, workspace, locale, { level = 'beginner' } = {}) {
  setLocale(Blockly, locale);
  const saved = Blockly.serialization.workspaces.save(workspace);
  Blockly.serialization.workspaces.load(saved, workspace);
  workspace.updateToolbox(toolbox({ level, locale }));
}

/**
 * Toolbox search as the child types: a first "Search results" category with the level's
 * matching blocks, opened; an empty query puts the plain toolbox back.
 */
function searchToolbox(workspace, query, { level = 'beginner', locale = 'en' } = {}) {
  workspace.updateToolbox(toolbox({ level, locale, search: query }));
  const box = workspace.getToolbox();
  if (query.trim()) box.selectItemByPosition(0);
  else box.clearSelection();
}

/**
 * Workspace search: the ids of the blocks whose words, numbers or names match, in
 * workspace order; the `index`-th match (wrapping round) is selected and scrolled to.
 */
function searchWorkspace(Blockly, workspace, query, { locale = 'en', index = 0 } = {}) {
  const ids = findBlocksInWorkspace(Blockly.serialization.workspaces.save(workspace), query, { locale });
  if (ids.length) {
    const id = ids[((index % ids.length) + ids.length) % ids.length];
    Blockly.common.setSelected(workspace.getBlockById(id));
    workspace.centerOnBlock(id);
  }
  return ids;
}

module.exports = {
  defineBlocks, injectOptions, setupWorkspace, switchLanguage, searchToolbox, searchWorkspace, setLocale, ourMessages, LOCALES, LEVELS,
  toolbox, toolboxBlockTypes, wordForBlockType, primitiveBlock, blockDefinitions, themeDefinition,
  astToWorkspace, workspaceToAst, BlocksError, searchBlockTypes, findBlocksInWorkspace, explainProblem,
};
