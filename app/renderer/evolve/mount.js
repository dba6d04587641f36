'use strict';
// Plugs the evolve panel into the IDE: the Evolve button opens it over the workbench, its
// workers are the bundle's dist/evolve-worker.js (evolution) and dist/sim-worker.js (replays),
// and "open as blocks" lands a program in the workspace as one undoable step.
const { astToWorkspace } = require('../../../blocks');
const { createSimChannel } = require('../sim-channel');
const { downloadBlob } = require('../download');
const { createEvolvePanel } = require('./panel');
const { createEvolveClient } = require('./evolve-client');
const { installLocking } = require('./locks');
const { createEvolveWords } = require('./words');
const shippedGrammars = require('./shipped-grammars');

const canUseWorkers = () => typeof Worker === 'function' && location.protocol !== 'file:';

/** Replaces the workspace with the program's blocks (undoable), a comment on the top block. */
function loadUndoably(Blockly, workspace, ast, comment) {
  const json = astToWorkspace(ast);
  const top = json.blocks.blocks[0];
  top.icons = { ...(top.icons || {}), comment: { text: comment, pinned: true, height: 90, width: 300 } };
  Blockly.serialization.workspaces.load(json, workspace, { recordUndo: true });
}

/**
 * @param {{Blockly, editor, i18n, button: HTMLElement, container: HTMLElement,
 *   program: () => Object|null, useRunSettings: ({arena, steps, seed, team, evolvedFrom}) => void}} deps
 *   useRunSettings: the setting a behaviour opened as blocks runs in (team: its copies sharing the arena;
 *   evolvedFrom: the evolved program, which the project remembers), recorded in the blocks' undo group
 * @returns {{panel, relabel()}} relabel after the app's language changed
 */
function mountEvolvePanel({ Blockly, editor, i18n, button, container, program, useRunSettings }) {
  const words = createEvolveWords(i18n);
  const t = words.t;
  const root = container.ownerDocument.createElement('section');
  root.id = 'evolve-panel';
  root.className = 'evolve-panel';
  root.setAttribute('role', 'region');
  root.setAttribute('aria-label', t('evolve'));
  root.dataset.evI18nAria = 'evolve'; // a language switch renames the region
  root.hidden = true;
  container.append(root);

  const panel = createEvolvePanel({
    root, t, shippedGrammars,
    client: createEvolveClient({ createWorker: () => (canUseWorkers() ? new Worker('dist/evolve-worker.js') : null) }),
    sim: createSimChannel({ createWorker: () => (canUseWorkers() ? new Worker('dist/sim-worker.js') : null) }),
    program,
    workspaceJson: () => editor.saveJson(),
    level: () => editor.settings.level,
    devicePixelRatio: window.devicePixelRatio || 1,
    download: (blob, name) => downloadBlob(container.ownerDocument, blob, name),
    // One undo group: the project's setting (useRunSettings records it, main.js) and the blocks go back together.
    openProgram: (ast, { arena, steps, seed, team, comment, evolvedFrom }) => {
      Blockly.Events.setGroup(true);
      try {
        useRunSettings({ arena, steps, seed, team, evolvedFrom });
        loadUndoably(Blockly, editor.workspace, ast, comment);
      } finally {
        Blockly.Events.setGroup(false);
      }
      panel.close();
    },
  });
  installLocking(Blockly, editor.workspace, { t });
  root.querySelector('#ev-close').addEventListener('click', () => panel.close());
  // Esc leaves the panel, and the keyboard goes back to the button that opened it.
  root.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || event.defaultPrevented) return;
    event.preventDefault();
    panel.close();
    button.focus();
  });
  button.disabled = false;
  button.removeAttribute('aria-disabled');
  // Opening puts the keyboard in the panel (at its goal, the first choice), so Esc, Tab and a
  // screen reader start there, as in the robot panel.
  button.addEventListener('click', () => {
    if (!root.hidden) return panel.close();
    panel.open();
    root.querySelector('input[name="ev-goal"]:checked').focus();
  });
  const relabel = () => {
    words.apply(container.ownerDocument);
    panel.relabel();
  };
  relabel();
  return { panel, relabel };
}

module.exports = { mountEvolvePanel, loadUndoably };
