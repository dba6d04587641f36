'use strict';
// The editor's contrast switch with the real Blockly: the theme changes live, the blocks stay,
// and it is not an edit of the program.
const Blockly = require('../blocks/blockly');
const { parse } = require('../../../lang');
const { createEditor } = require('../../../app/renderer/editor');

test('starts in the remembered theme and switches both ways without touching the program', () => {
  document.body.innerHTML = '<div id="blocks" style="width: 600px; height: 400px"></div>';
  const onChange = jest.fn();
  const editor = createEditor({ Blockly, container: document.getElementById('blocks'), onChange });
  editor.start({ language: 'en', level: 'beginner', highContrast: true });
  expect(editor.workspace.getTheme().name).toBe('evobot-high-contrast');
  expect(editor.settings.highContrast).toBe(true);
  editor.loadAst(parse('repeat 2 [ forward left 90 ]'));
  const before = JSON.stringify(editor.saveJson());
  const motion = () => editor.workspace.getAllBlocks(true).find((b) => b.type === 'evobot_forward').getColour();

  const darkMotion = motion();
  editor.setHighContrast(false);
  expect(editor.workspace.getTheme().name).toBe('evobot');
  expect(editor.settings.highContrast).toBe(false);
  expect(motion()).not.toBe(darkMotion);
  editor.setHighContrast(true);
  expect(editor.workspace.getTheme().name).toBe('evobot-high-contrast');
  expect(motion()).toBe(darkMotion);
  expect(JSON.stringify(editor.saveJson())).toBe(before);
  expect(onChange).not.toHaveBeenCalled();
  editor.workspace.dispose();
});
