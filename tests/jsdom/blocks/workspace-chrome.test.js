'use strict';
// After a language switch the workspace and its trash can are renamed in the new language
// (Blockly itself names them only when it makes them). Its zoom buttons are the IDE's, over the
// workspace (app/renderer/zoom-buttons.js): Blockly makes none.
const Blockly = require('./blockly');
const { injectOptions, setLocale } = require('../../../blocks');
const { renameWorkspaceChrome } = require('../../../app/renderer/blockly-chrome');
const BLOCKLY_DE = require('../../../blocks/msg/blockly-de.json');

afterEach(() => setLocale(Blockly, 'en'));

test('trash can and workspace follow a switch to German; Blockly draws no zoom controls', () => {
  document.body.innerHTML = '<div id="blocks" style="width: 600px; height: 400px"></div>';
  const workspace = Blockly.inject('blocks', injectOptions({ locale: 'en' }));
  const label = (selector) => document.querySelector(selector).getAttribute('aria-label');
  expect(document.querySelector('.blocklyZoom')).toBeNull();
  expect(label('.blocklyTrash')).toBe(Blockly.Msg.ARIA_LABEL_TRASH_EMPTY);
  expect(document.getElementById(workspace.id).getAttribute('aria-label')).toBe('Blocks workspace.');

  setLocale(Blockly, 'de');
  renameWorkspaceChrome(Blockly, workspace);
  expect(label('.blocklyTrash')).toBe(BLOCKLY_DE.ARIA_LABEL_TRASH_EMPTY);
  // The main workspace's group carries its id (Blockly's own flyouts are workspaces too).
  expect(document.getElementById(workspace.id).getAttribute('aria-label')).toBe(BLOCKLY_DE.WORKSPACE_LABEL_PLAIN);
  workspace.dispose();
});
