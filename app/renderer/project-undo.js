'use strict';
// Project changes that belong to a blocks change, in Blockly's undo stack. "Open as blocks" (an
// evolved card) replaces the blocks and also the project's title, arena, run settings and robots:
// those go in as one event of the same undo group as the blocks' load, so one Undo (Ctrl+Z or the
// Undo button) takes back all of it, and Redo brings all of it again.

const EVENT_TYPE = 'evobot_project_change';

/**
 * @param {object} Blockly
 * @param {object} workspace the blocks' workspace (its undo stack)
 * @param {{read: () => object, apply: (state: object) => void}} project read: the project's part
 *   a change may touch, as a value; apply: shows such a value again (undo: the one before)
 * @returns {{change: (fn: () => void) => void}} change runs `fn` (which changes the project) as
 *   one undoable step, in the Blockly event group open at the time
 */
function createProjectUndo(Blockly, workspace, { read, apply }) {
  class ProjectChange extends Blockly.Events.Abstract {
    constructor(before, after) {
      super();
      this.type = EVENT_TYPE;
      this.isBlank = false;
      this.workspaceId = workspace.id;
      this.before = before;
      this.after = after;
    }

    run(forward) {
      apply(forward ? this.after : this.before);
    }
  }

  return {
    change(fn) {
      const before = read();
      fn();
      Blockly.Events.fire(new ProjectChange(before, read()));
    },
  };
}

module.exports = { createProjectUndo };
