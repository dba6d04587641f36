'use strict';
// A block moved with the keyboard (taken from the toolbox with Enter, or moved with M) is put
// down with Enter. Then Blockly's "use the arrow keys to move" hint has done its job and goes,
// and the live region says where the block went: after or inside which block, or on its own
// on the workspace (where it does not run), so a child who cannot see the blocks knows.
const MOVE_HINTS = ['constrainedMoveHint', 'unconstrainedMoveHint']; // Blockly's toast ids
const LABEL_LENGTH = 40;

/** What a block itself says ("move forward"): its own words, not its icons' names or its inner blocks. */
function blockWords(Blockly, block) {
  const words = block.inputList.flatMap((input) => input.fieldRow)
    .filter((field) => field.isVisible() && !(field instanceof Blockly.FieldImage))
    .map((field) => field.getText().trim()).filter(Boolean).join(' ');
  return words.length > LABEL_LENGTH ? `${words.slice(0, LABEL_LENGTH - 1)}…` : words;
}

/** Where a block sits now: {word, vars} for the announcement's message. */
function whereItWent(Blockly, block) {
  const name = blockWords(Blockly, block);
  const previous = block.getPreviousBlock();
  if (previous && previous.getNextBlock() === block) return { word: 'kbDropAfter', vars: { block: name, other: blockWords(Blockly, previous) } };
  const parent = block.getSurroundParent() || block.getParent();
  if (parent) return { word: 'kbDropInside', vars: { block: name, other: blockWords(Blockly, parent) } };
  return { word: 'kbDropLoose', vars: { block: name } };
}

/**
 * @param {object} Blockly  @param {object} workspace the main workspace
 * @param {{t: (key, vars) => string, status: HTMLElement}} options status: a role="status" element
 */
function installKeyboardDrop(Blockly, workspace, { t, status }) {
  // Blockly fires its events in batches, after the keys that caused them: a drag that ended
  // while the last input was a key was a keyboard move (a pointer drag ends with a pointerup).
  let byKeyboard = false;
  const host = workspace.getInjectionDiv();
  host.addEventListener('keydown', () => { byKeyboard = true; }, true);
  host.addEventListener('pointerdown', () => { byKeyboard = false; }, true);
  workspace.addChangeListener((event) => {
    if (event.type !== Blockly.Events.BLOCK_DRAG || event.isStart || !byKeyboard) return;
    for (const id of MOVE_HINTS) Blockly.Toast.hide(workspace, id);
    const block = workspace.getBlockById(event.blockId);
    if (!block) return; // dropped on the toolbox: deleted (Undo brings it back)
    const { word, vars } = whereItWent(Blockly, block);
    status.textContent = t(word, vars);
  });
}

module.exports = { installKeyboardDrop };
