'use strict';
// After a language switch the workspace is renamed in the new language (Blockly itself names it
// only when it makes it). Its zoom and undo buttons are the IDE's, over the workspace
// (app/renderer/zoom-buttons.js, undo-buttons.js): Blockly makes no zoom controls and no trash can,
// which sat on a long program's blocks at 1024 px.
const Blockly = require('./blockly');
const { injectOptions, setLocale } = require('../../../blocks');
const { renameWorkspaceChrome } = require('../../../app/renderer/blockly-chrome');
const BLOCKLY_DE = require('../../../blocks/msg/blockly-de.json');

afterEach(() => setLocale(Blockly, 'en'));

test('the workspace follows a switch to German; Blockly draws no zoom controls and no trash can', () => {
  document.body.innerHTML = '<div id="blocks" style="width: 600px; height: 400px"></div>';
  const workspace = Blockly.inject('blocks', injectOptions({ locale: 'en' }));
  expect(document.querySelector('.blocklyZoom')).toBeNull();
  expect(document.querySelector('.blocklyTrash')).toBeNull();
  expect(document.getElementById(workspace.id).getAttribute('aria-label')).toBe('Blocks workspace.');

  setLocale(Blockly, 'de');
  renameWorkspaceChrome(Blockly, workspace);
  // The main workspace's group carries its id (Blockly's own flyouts are workspaces too).
  expect(document.getElementById(workspace.id).getAttribute('aria-label')).toBe(BLOCKLY_DE.WORKSPACE_LABEL_PLAIN);
  workspace.dispose();
});
