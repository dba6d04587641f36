'use strict';
// The search box over the blocks with the real editor and Blockly: typing filters the toolbox
// (in the child's language), Enter selects the next matching workspace block, Escape restores.
const Blockly = require('../blocks/blockly');
const { setLocale } = require('../../../blocks');
const { parse } = require('../../../lang');
const { createEditor } = require('../../../app/renderer/editor');
const { createBlockSearch } = require('../../../app/renderer/search-box');
const { createI18n } = require('../../../app/renderer/i18n');

let editor;
let $;

function mount(language) {
  document.body.innerHTML = `
    <input type="search" id="block-search"><button type="button" id="btn-find-block">Find</button>
    <span id="block-search-status" role="status"></span>
    <div id="blocks" style="width: 800px; height: 600px"></div>`;
  $ = (id) => document.getElementById(id);
  editor = createEditor({ Blockly, container: $('blocks'), onChange: () => {} });
  editor.start({ language, level: 'beginner' });
  const search = createBlockSearch({ input: $('block-search'), findButton: $('btn-find-block'), status: $('block-search-status'), editor, t: createI18n(language).t });
  search.relabel();
  return search;
}

afterEach(() => {
  editor.workspace.dispose();
  setLocale(Blockly, 'en');
});

function type(text) {
  $('block-search').value = text;
  $('block-search').dispatchEvent(new Event('input'));
}
const press = (key, options = {}) => $('block-search').dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true, cancelable: true, ...options }));

/** The toolbox's categories, each with the block types it lists. */
function toolboxShown() {
  const definition = editor.workspace.options.languageTree;
  return definition.contents.map((category) => ({
    name: category.name,
    blocks: (category.contents || []).filter((item) => item.kind === 'block').map((item) => item.type),
  }));
}

const selectedId = () => Blockly.getSelected() && Blockly.getSelected().id;

test('typing a German word lists the matching blocks first, opened; Escape puts the plain toolbox back', () => {
  mount('de');
  const plain = toolboxShown();
  expect(plain[0].name).not.toBe('%{BKY_EVOBOT_CAT_SEARCH}');
  type('vorwärts');
  const [results] = toolboxShown();
  expect(results.name).toBe('%{BKY_EVOBOT_CAT_SEARCH}');
  expect(results.blocks).toContain('evobot_forward');
  expect(results.blocks).not.toContain('evobot_left');
  expect(editor.workspace.getToolbox().getSelectedItem().getName()).toBe('Suchergebnisse');
  expect($('block-search').placeholder).toBe('Blöcke suchen…');

  press('Escape');
  expect($('block-search').value).toBe('');
  expect(toolboxShown()).toEqual(plain);
  expect(editor.workspace.getToolbox().getSelectedItem()).toBeNull();
});

test('the filter stays on through a level switch', () => {
  mount('en');
  type('repeat');
  editor.setLevel('expert');
  expect(toolboxShown()[0]).toEqual({ name: '%{BKY_EVOBOT_CAT_SEARCH}', blocks: expect.arrayContaining(['evobot_repeat']) });
});

test('Enter selects and focuses each matching workspace block in turn, Shift+Enter goes back, and the status counts', () => {
  mount('en');
  editor.loadAst(parse('forward\nleft 90\nforward\nright 45'));
  type('forward');
  const forwards = editor.workspace.getAllBlocks(true).filter((b) => b.type === 'evobot_forward').map((b) => b.id);
  expect(forwards).toHaveLength(2);

  press('Enter');
  expect(selectedId()).toBe(forwards[0]);
  expect($('block-search-status').textContent).toBe('Block 1 of 2 on the workspace');
  // The found block has the keyboard (Blockly's block navigation works on it at once).
  expect($('blocks').contains(document.activeElement)).toBe(true);
  expect(document.activeElement.id).toBe(editor.workspace.getBlockById(forwards[0]).getFocusableElement().id);
  press('Enter');
  expect(selectedId()).toBe(forwards[1]);
  expect($('block-search-status').textContent).toBe('Block 2 of 2 on the workspace');
  $('btn-find-block').click(); // the button goes on round to the first again
  expect(selectedId()).toBe(forwards[0]);
  press('Enter', { shiftKey: true });
  expect(selectedId()).toBe(forwards[1]);
});

test('Ctrl+F (or Cmd+F) brings the keyboard back to the box with its text selected', () => {
  mount('en');
  type('left');
  $('btn-find-block').focus();
  const ctrlF = new KeyboardEvent('keydown', { key: 'f', ctrlKey: true, bubbles: true, cancelable: true });
  document.body.dispatchEvent(ctrlF);
  expect(ctrlF.defaultPrevented).toBe(true);
  expect(document.activeElement).toBe($('block-search'));
  expect([$('block-search').selectionStart, $('block-search').selectionEnd]).toEqual([0, 4]);
  $('btn-find-block').focus();
  document.body.dispatchEvent(new KeyboardEvent('keydown', { key: 'F', metaKey: true, bubbles: true }));
  expect(document.activeElement).toBe($('block-search'));
  $('btn-find-block').focus();
  document.body.dispatchEvent(new KeyboardEvent('keydown', { key: 'f', bubbles: true })); // a plain f is typing
  expect(document.activeElement).toBe($('btn-find-block'));
});

test('a word no workspace block has says so, in the UI language', () => {
  mount('fr');
  editor.loadAst(parse('forward'));
  type('zzz');
  press('Enter');
  expect($('block-search-status').textContent).toBe('Aucun bloc de l’espace de travail ne correspond à « zzz ».');
  type('zzzz'); // a new query forgets the last find
  expect($('block-search-status').textContent).toBe('');
});
