'use strict';
// The Blockly workspace: injected offline (no sounds, local media), rebuilt when the
// language or toolbox level changes, and read and written only as AST (blocks/convert.js).
const { defineBlocks, toolbox } = require('../../blocks');
const { astToWorkspace, workspaceToAst } = require('../../blocks/convert');
const { blocklyMessages } = require('./blockly-locale');

const MEDIA_PATH = 'dist/media/';

/**
 * @param {{Blockly: object, container: HTMLElement, onChange: () => void}} options
 *   onChange runs after each edit the user makes (not after loads done here).
 */
function createEditor({ Blockly, container, onChange }) {
  let workspace = null;
  let loading = 0;
  let settings = { level: 'beginner', language: 'en' };

  function inject() {
    Blockly.setLocale(blocklyMessages(settings.language));
    defineBlocks(Blockly);
    workspace = Blockly.inject(container, {
      toolbox: toolbox({ level: settings.level }),
      media: MEDIA_PATH,
      sounds: false,
      renderer: 'zelos',
      trashcan: true,
      zoom: { controls: true, wheel: true, startScale: 0.8, maxScale: 2, minScale: 0.4 },
      move: { scrollbars: true, drag: true, wheel: false },
      grid: { spacing: 24, length: 2, colour: '#e3e7f5', snap: true },
    });
    workspace.addChangeListener((event) => {
      if (loading > 0 || event.isUiEvent) return;
      onChange();
    });
  }

  function withoutEvents(fn) {
    loading += 1;
    try {
      fn();
    } finally {
      // Blockly fires change events asynchronously; let them drain before listening again.
      setTimeout(() => { loading -= 1; }, 0);
    }
  }

  const api = {
    get workspace() { return workspace; },
    get settings() { return { ...settings }; },
    start(initial = {}) {
      settings = { ...settings, ...initial };
      inject();
    },
    /** The workspace as Blockly JSON (what a project stores). */
    saveJson() {
      return Blockly.serialization.workspaces.save(workspace);
    },
    loadJson(json) {
      withoutEvents(() => {
        Blockly.serialization.workspaces.load(json, workspace);
      });
    },
    /** The program the blocks show; its nodes carry block ids for highlighting. */
    getAst() {
      return workspaceToAst(api.saveJson());
    },
    loadAst(ast) {
      api.loadJson(astToWorkspace(ast));
    },
    highlight(blockId) {
      if (workspace) workspace.highlightBlock(blockId || null);
    },
    /** Rebuilds the workspace in another language or toolbox level, keeping its blocks. */
    reconfigure(next) {
      const json = api.saveJson();
      workspace.dispose();
      settings = { ...settings, ...next };
      inject();
      api.loadJson(json);
    },
    resize() {
      if (workspace) Blockly.svgResize(workspace);
    },
  };
  return api;
}

module.exports = { createEditor };
