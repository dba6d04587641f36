'use strict';
// The text view beside the blocks: what a child types becomes blocks, and the blocks' own
// change events that follow (Blockly reports its load a moment later) must not undo the
// "agree" status or rewrite the child's text while it is still the same program.
const { createCodeView } = require('../../../app/renderer/code-view');
const { parse } = require('../../../lang');

function setUp() {
  document.body.innerHTML = '<textarea id="t"></textarea><p id="s"></p>';
  const textarea = document.getElementById('t');
  const status = document.getElementById('s');
  const applied = [];
  const view = createCodeView({ textarea, status, t: (key) => key, onProgram: (ast) => applied.push(ast) });
  const type = (text) => {
    textarea.value = text;
    textarea.dispatchEvent(new Event('input'));
    textarea.dispatchEvent(new Event('blur'));
  };
  return { textarea, status, applied, view, type };
}

test('the blocks re-reporting the typed program keep the status and the child\'s own text', () => {
  const { textarea, status, applied, view, type } = setUp();
  type('forward'); // no final newline: the canonical text differs from what was typed
  expect(applied).toHaveLength(1);
  expect(status.textContent).toBe('textOk');
  view.showAst(parse('forward'));
  expect(status.textContent).toBe('textOk');
  expect(textarea.value).toBe('forward');
});

test('another program from the blocks replaces the text; going back shows that program again', () => {
  const { textarea, status, view, type } = setUp();
  type('forward');
  view.showAst(parse('left'));
  expect(textarea.value).toBe('left\n');
  expect(status.textContent).toBe('');
  view.showAst(parse('forward'));
  expect(textarea.value).toBe('forward\n');
});

test('a typing error is said and blocks nothing else', () => {
  const { status, applied, view, type } = setUp();
  type('forward [');
  expect(applied).toHaveLength(0);
  expect(status.textContent).toBe('textErrorLine');
  expect(view.hasError).toBe(true);
});
