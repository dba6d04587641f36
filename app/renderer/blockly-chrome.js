'use strict';
// Blockly names its workspace once, when it makes it, in the language of that moment: after a
// language switch it is renamed here in Blockly's (switched) messages, so a screen reader hears
// the UI language there too. Blockly draws no other controls in it: the zoom and undo buttons are
// the IDE's, over the workspace (zoom-buttons.js, undo-buttons.js).

/** Renames the workspace (and its count of stacks) in Blockly.Msg's words. */
function renameWorkspaceChrome(Blockly, workspace) {
  workspace.setInitialAriaContext();
}

module.exports = { renameWorkspaceChrome };
