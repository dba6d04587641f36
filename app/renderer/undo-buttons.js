'use strict';
// Undo and Redo for the blocks, in the row over the workspace. Blockly's trash can is left out
// (blocks/index.js): at 1024 px it sat on the blocks of a long program. A block dragged back to
// the toolbox, or deleted with the keyboard, is gone as in Blockly, and Undo (or Ctrl+Z) brings it
// back; so does it for "Open as blocks", with the project's title and arena (project-undo.js).

/**
 * @param {{workspace: object, buttons: {undo: HTMLButtonElement, redo: HTMLButtonElement}}} deps
 *   workspace: the Blockly workspace (its undo and redo stacks)
 */
function installUndoButtons({ workspace, buttons }) {
  // Each button is off while there is nothing to take back or to do again.
  const refresh = () => {
    buttons.undo.disabled = workspace.getUndoStack().length === 0;
    buttons.redo.disabled = workspace.getRedoStack().length === 0;
  };
  buttons.undo.addEventListener('click', () => {
    workspace.undo(false);
    refresh();
  });
  buttons.redo.addEventListener('click', () => {
    workspace.undo(true);
    refresh();
  });
  workspace.addChangeListener(refresh);
  refresh();
}

module.exports = { installUndoButtons };
