'use strict';
const en = require('../../blocks/msg/en.json');
const de = require('../../blocks/msg/de.json');
const fr = require('../../blocks/msg/fr.json');
const blocklyEn = require('blockly/msg/en');
const { blockDefinitions } = require('../../blocks/records');
const { toolbox } = require('../../blocks/toolbox');
const { translate } = require('../../blocks/messages');
const { PROBLEM_CODES } = require('../../blocks/convert');

const placeholders = (text) => (text.match(/%\d/g) || []).sort();

describe('messages', () => {
  test.each([['de', de], ['fr', fr]])('%s has exactly the English keys, each translated with the same placeholders', (_locale, messages) => {
    expect(Object.keys(messages).sort()).toEqual(Object.keys(en).sort());
    for (const [key, text] of Object.entries(en)) {
      expect([key, placeholders(messages[key])]).toEqual([key, placeholders(text)]);
      expect([key, messages[key].trim().length > 0]).toEqual([key, true]);
    }
  });

  test('every message key the blocks and toolbox use exists (ours in en.json, the rest in Blockly\'s)', () => {
    const text = JSON.stringify([blockDefinitions(), toolbox({ level: 'expert', search: 'left' }), toolbox({ level: 'expert', search: 'zzz' })]);
    const keys = [...new Set([...text.matchAll(/%\{BKY_([A-Z0-9_]+)\}/g)].map((m) => m[1]))];
    expect(keys.length).toBeGreaterThan(50);
    for (const key of keys) expect([key, key in en || key in blocklyEn]).toEqual([key, true]);
  });

  test('every message of ours is used by some block, category or label', () => {
    const text = JSON.stringify([blockDefinitions(), toolbox({ level: 'expert', search: 'zzz' }), toolbox({ level: 'expert' })]);
    // Category names are built from the category list; the search category only appears with a query;
    // a colour shade's words are put together by its block (colour-shade.js).
    const problems = PROBLEM_CODES.map((code) => `EVOBOT_PROBLEM_${code}`);
    const shadeWords = Object.values(require('../../blocks/colour-shade').TONE_WORDS);
    const used = (key) => text.includes(`BKY_${key}}`) || key === 'EVOBOT_CAT_SEARCH' || problems.includes(key) || shadeWords.includes(key);
    for (const key of Object.keys(en)) expect([key, used(key)]).toEqual([key, true]);
  });

  test('every problem a child can make has a sentence', () => {
    for (const code of PROBLEM_CODES) expect([code, typeof en[`EVOBOT_PROBLEM_${code}`]]).toEqual([code, 'string']);
  });

  test('translate resolves our keys and Blockly\'s in the chosen language', () => {
    expect(translate('%{BKY_EVOBOT_FORWARD} / %{BKY_CONTROLS_IF_MSG_ELSE}', 'de')).toBe('vorwärts fahren / sonst');
  });
});
