'use strict';
// A pasted or duplicated block lands beside its original, where Blockly puts it, but never on
// top of other blocks: it moves down until it covers none of the workspace's other stacks.
const GAP = 16;

function overlaps(a, b) {
  return a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;
}

/** Moves `block` (a new top block) down until its box meets no other top block's. */
function moveClear(block) {
  const workspace = block.workspace;
  for (let tries = 0; tries < 200; tries++) {
    const box = block.getBoundingRectangle();
    const hit = workspace.getTopBlocks(false).find((other) => other !== block && overlaps(box, other.getBoundingRectangle()));
    if (!hit) return;
    block.moveBy(0, hit.getBoundingRectangle().bottom + GAP - box.top);
  }
}

/** Wraps an action that makes a block (paste, duplicate) so its new top block ends clear of the others. */
function placingClear(Blockly, workspace, action) {
  return (...args) => {
    const before = new Set(workspace.getAllBlocks(false).map((b) => b.id));
    const result = action(...args);
    const made = workspace.getTopBlocks(false).filter((b) => !before.has(b.id));
    for (const block of made) moveClear(block);
    return result;
  };
}

/** Paste and duplicate (keys and the block's menu) keep their blocks clear of the others. */
function keepPastesClear(Blockly, workspace) {
  const shortcuts = Blockly.ShortcutRegistry.registry;
  for (const name of ['paste', 'duplicate']) {
    const item = shortcuts.getRegistry()[name]; // a copy of the entry: put the wrapped one back
    if (!item) continue;
    shortcuts.unregister(name);
    shortcuts.register({ ...item, callback: placingClear(Blockly, workspace, item.callback.bind(item)) });
  }
  const duplicate = Blockly.ContextMenuRegistry.registry.getItem('blockDuplicate');
  if (duplicate) duplicate.callback = placingClear(Blockly, workspace, duplicate.callback.bind(duplicate));
}

module.exports = { keepPastesClear };
