'use strict';
// Every catalogue of ours has every key in English, German and French, with the same
// placeholders, so no language shows a key name, an English fallback or an unfilled {slot}.
const fs = require('fs');
const path = require('path');
const { CATALOGUES: APP, createI18n } = require('../../../app/renderer/i18n');
const { WORDS: EVOLVE } = require('../../../app/renderer/evolve/words');
const { WORDS: ROBOT } = require('../../../app/renderer/robot/words');
const { TITLES: ARENA_TITLES, builtInArenaTitle } = require('../../../app/renderer/arena-titles');
const { builtInNames, listArenas } = require('../../../sim/arenas');
const { exampleTitle } = require('../../../app/renderer/examples');

const BLOCKS = {
  en: require('../../../blocks/msg/en.json'),
  de: require('../../../blocks/msg/de.json'),
  fr: require('../../../blocks/msg/fr.json'),
};
const LANGUAGES = ['en', 'de', 'fr'];
const CATALOGUES = { 'app/renderer/msg': APP, 'evolve/words.js': EVOLVE, 'robot/words.js': ROBOT, 'blocks/msg': BLOCKS };

/** The slots a text fills: {name} (ours), %1 and %{BKY_…} (Blockly's); a list's are per item. */
function slots(text) {
  const items = Array.isArray(text) ? text : [text];
  return items.map((item) => (String(item).match(/\{\w+\}|%\d+|%\{BKY_\w+\}/g) || []).sort());
}

/** [language, key] of every key one language lacks or another has in excess. */
function keyGaps(catalogue) {
  const keys = new Set(LANGUAGES.flatMap((language) => Object.keys(catalogue[language])));
  return [...keys].flatMap((key) => LANGUAGES.filter((language) => !(key in catalogue[language])).map((language) => [language, key]));
}

describe.each(Object.entries(CATALOGUES))('the %s catalogue', (name, catalogue) => {
  test('has every key in en, de and fr', () => {
    expect(keyGaps(catalogue)).toEqual([]);
  });

  test('fills the same placeholders (and list lengths) in every language', () => {
    const differing = Object.keys(catalogue.en).flatMap((key) => LANGUAGES
      .filter((language) => JSON.stringify(slots(catalogue[language][key])) !== JSON.stringify(slots(catalogue.en[key])))
      .map((language) => ({ key, language, en: catalogue.en[key], text: catalogue[language][key] })));
    expect(differing).toEqual([]);
  });

  test('has no empty texts', () => {
    const empty = LANGUAGES.flatMap((language) => Object.entries(catalogue[language])
      .filter(([, text]) => (Array.isArray(text) ? text : [text]).some((item) => String(item).trim() === ''))
      .map(([key]) => [language, key]));
    expect(empty).toEqual([]);
  });
});

describe('built-in arena titles', () => {
  test('German and French name every built-in arena, and nothing else', () => {
    for (const language of ['de', 'fr']) expect(Object.keys(ARENA_TITLES[language]).sort()).toEqual(builtInNames().sort());
  });

  test('English is the arena file\'s own title; other languages differ from it', () => {
    for (const arena of listArenas()) {
      expect(builtInArenaTitle(arena, 'en')).toBe(arena.title);
      expect(builtInArenaTitle(arena, 'de')).not.toBe(arena.title);
      expect(builtInArenaTitle(arena, 'fr')).not.toBe(arena.title);
    }
    expect(builtInArenaTitle({ name: 'maze1', title: 'Maze I' }, 'de')).toBe('Labyrinth I');
  });
});

describe('example titles', () => {
  test('a shipped example is titled in the UI language; any other keeps its own title', () => {
    const i18n = createI18n('de');
    expect(exampleTitle({ file: 'maze3-solution.txt', title: 'Maze III solution evolved by GE' }, i18n.t, i18n.has)).toBe('Lösung für Labyrinth III');
    expect(exampleTitle({ file: 'my-roamer.txt', title: 'My roamer' }, i18n.t, i18n.has)).toBe('My roamer');
  });

  test('every shipped example has a title', () => {
    const shipped = fs.readdirSync(path.join(__dirname, '../../../examples')).filter((f) => /\.(txt|evobot)$/.test(f));
    const untitled = shipped.filter((file) => !(`example_${file.replace(/\.[a-z]+$/, '')}` in APP.en));
    expect(untitled).toEqual([]);
  });
});
