'use strict';
// Our translations of the labels Blockly 13's own de/fr files leave in English (its newer
// screen-reader and workspace names): each fills a real gap, and setLocale applies them.
const blocklyEn = require('blockly/msg/en');
const { setLocale, blocklyMessages } = require('../../blocks/messages');

const LEFTOVERS = { de: require('../../blocks/msg/blockly-de.json'), fr: require('../../blocks/msg/blockly-fr.json') };
const BLOCKLY_OWN = { de: () => require('blockly/msg/de'), fr: () => require('blockly/msg/fr') };
const placeholders = (text) => (text.match(/%\d/g) || []).sort();

// Blockly.setLocale copies the messages into Blockly.Msg; this stand-in does the same in Node.
const Blockly = { Msg: {}, setLocale(messages) { Object.assign(this.Msg, messages); } };

describe.each(Object.keys(LEFTOVERS))('Blockly leftovers in %s', (locale) => {
  const ours = LEFTOVERS[locale];

  test('cover the screen-reader names the IDE shows, and more', () => {
    for (const key of ['ZOOM_IN', 'ZOOM_OUT', 'RESET_ZOOM', 'OPEN_TRASH', 'WORKSPACE_LABEL_PLAIN']) expect(ours).toHaveProperty([key]);
    expect(Object.keys(ours).length).toBeGreaterThan(50);
  });

  test('each key is one of Blockly\'s English messages, worded apart from English with the same placeholders', () => {
    for (const [key, text] of Object.entries(ours)) {
      expect([key, typeof blocklyEn[key]]).toEqual([key, 'string']);
      expect([key, text.trim().length > 0, text === text.trim() || /^ /.test(blocklyEn[key])]).toEqual([key, true, true]);
      expect([key, text]).not.toEqual([key, blocklyEn[key]]);
      expect([key, placeholders(text)]).toEqual([key, placeholders(blocklyEn[key])]);
    }
  });

  test('each fills a gap: Blockly\'s own file still has the English text there', () => {
    const own = BLOCKLY_OWN[locale]();
    for (const key of Object.keys(ours)) expect([key, own[key]]).toEqual([key, blocklyEn[key]]);
  });

  test('setLocale lays them over Blockly\'s own messages', () => {
    setLocale(Blockly, 'en');
    setLocale(Blockly, locale);
    for (const [key, text] of Object.entries(ours)) expect([key, Blockly.Msg[key]]).toEqual([key, text]);
    expect(blocklyMessages(locale).ZOOM_IN).toBe(ours.ZOOM_IN);
    setLocale(Blockly, 'en');
    expect(Blockly.Msg.ZOOM_IN).toBe(blocklyEn.ZOOM_IN);
  });
});
