'use strict';
// Block comments across a text edit. The text has no comments, so when typed text replaces
// the blocks, each comment moves to the new block that "is" the old one: the blocks of both
// workspaces in reading order are aligned by type (a longest common subsequence), so a line
// inserted or deleted above a commented block does not lose or misplace its comment.
// Plain Blockly JSON (no Blockly import).

/** The non-shadow blocks of a workspace JSON in reading order (top stacks, then inputs, then next). */
function blocksInOrder(json) {
  const out = [];
  const visit = (block) => {
    if (!block) return;
    out.push(block);
    for (const input of Object.values(block.inputs || {})) visit(input.block);
    if (block.next) visit(block.next.block);
  };
  for (const top of (json && json.blocks && json.blocks.blocks) || []) visit(top);
  return out;
}

/** Pairs [oldIndex, newIndex] of a longest common subsequence of the two type lists. */
function alignByType(before, after) {
  const n = before.length;
  const m = after.length;
  const length = Array.from({ length: n + 1 }, () => new Uint32Array(m + 1));
  for (let i = n - 1; i >= 0; i--) {
    for (let j = m - 1; j >= 0; j--) {
      length[i][j] = before[i].type === after[j].type ? length[i + 1][j + 1] + 1 : Math.max(length[i + 1][j], length[i][j + 1]);
    }
  }
  const pairs = [];
  for (let i = 0, j = 0; i < n && j < m;) {
    if (before[i].type === after[j].type) {
      pairs.push([i, j]);
      i += 1;
      j += 1;
    } else if (length[i + 1][j] >= length[i][j + 1]) i += 1;
    else j += 1;
  }
  return pairs;
}

/**
 * Copies the comments of `previous` (the workspace being replaced) onto the matching blocks
 * of `next` (changed in place, and returned). A comment whose block is gone goes with it.
 */
function carryComments(previous, next) {
  const before = blocksInOrder(previous);
  if (!before.some((block) => block.icons && block.icons.comment)) return next;
  const after = blocksInOrder(next);
  for (const [i, j] of alignByType(before, after)) {
    const comment = before[i].icons && before[i].icons.comment;
    if (comment) after[j].icons = { ...(after[j].icons || {}), comment: { ...comment } };
  }
  return next;
}

module.exports = { carryComments };
