'use strict';
// Blockly names its workspace and trash can once, when it makes them, in the
// language of that moment: after a language switch they are renamed here in Blockly's
// (switched) messages, so a screen reader hears the UI language there too.

// Each control, by the class Blockly gives it, with the message it is named by.
const CONTROLS = [
  ['.blocklyTrash', (el) => (el.classList.contains('blocklyTrashFull') ? 'OPEN_TRASH' : 'ARIA_LABEL_TRASH_EMPTY')],
];

/** Renames the workspace (and its count of stacks) and its controls in Blockly.Msg's words. */
function renameWorkspaceChrome(Blockly, workspace) {
  workspace.setInitialAriaContext();
  for (const [selector, messageKey] of CONTROLS) {
    for (const el of workspace.getParentSvg().querySelectorAll(selector)) el.setAttribute('aria-label', Blockly.Msg[messageKey(el)]);
  }
}

module.exports = { renameWorkspaceChrome };
