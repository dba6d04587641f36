'use strict';
// What a block says on screen in the UI language (`turn right`, `if … else`), for a lesson's
// word (`right`, `ifelse`): the block's own messages (blocks/' definitions, Blockly's current
// messages), its slots shown as "…".
const { blockDefinitions, toolboxBlockTypes, wordForBlockType } = require('../../../blocks');

function blockLabel(Blockly, word) {
  const type = toolboxBlockTypes('expert').find((t) => [].concat(wordForBlockType(t) ?? []).includes(word));
  const definition = type && blockDefinitions().find((d) => d.type === type);
  if (!definition) return word;
  const parts = [];
  for (let i = 0; definition[`message${i}`] !== undefined; i += 1) {
    const args = definition[`args${i}`] || [];
    // Icons and statement slots say nothing; a value slot or field is "…".
    const message = definition[`message${i}`].replace(/%\{BKY_(\w+)\}/g, (_, key) => Blockly.Msg[key] ?? '');
    parts.push(message.replace(/%(\d+)/g, (_, n) => {
      const arg = args[Number(n) - 1];
      return !arg || arg.type === 'field_image' || arg.type === 'input_statement' || arg.type === 'input_dummy' ? '' : '…';
    }));
  }
  const text = parts.join(' ').replace(/\s+/g, ' ').trim();
  return text || word;
}

module.exports = { blockLabel };
