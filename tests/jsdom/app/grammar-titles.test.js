'use strict';
// The evolve panel's grammar picker names each shipped grammar by a title in the UI language,
// with a one-line description; the option's value stays the file stem a project stores.
const { mountTestPanel, shippedGrammarsOnDisk } = require('../evolve/panel-fixture');
const { grammarWords, WORDS } = require('../../../app/renderer/evolve/words');

const stems = Object.keys(shippedGrammarsOnDisk());

test.each(['en', 'de', 'fr'])('every shipped grammar has its own title and description in %s', (language) => {
  const t = (key) => WORDS[language][key];
  const shown = stems.map((stem) => grammarWords(stem, t));
  for (const { title, about } of shown) {
    expect(title).toEqual(expect.any(String));
    expect(about).toEqual(expect.any(String));
    expect(stems).not.toContain(title);
  }
  expect(new Set(shown.map((w) => w.title)).size).toBe(stems.length);
});

test('a grammar without words (a new file in grammars/) is shown by its stem', () => {
  expect(grammarWords('spirals', (key) => key)).toEqual({ title: 'spirals', about: '' });
});

test('the picker shows the titles in the UI language and keeps the stems as values', () => {
  const options = ($) => [...$('ev-grammar').options].map((o) => [o.value, o.textContent, o.title]);
  const english = options(mountTestPanel({ language: 'en' }).$);
  expect(english).toContainEqual(['colours-example2', 'Colour sensing (thesis example 2)', expect.stringMatching(/listing 5\.6/)]);
  expect(english).toContainEqual(['all-blocks', 'All the blocks', 'Every block of the language, for open-ended search.']);
  expect(english.map(([value]) => value)).toEqual(['toolbox', ...stems, 'file']);

  const { panel, $ } = mountTestPanel({ language: 'de' });
  panel.relabel();
  const german = options($);
  expect(german).toContainEqual(['colours-example2', 'Farben erkennen (Beispiel 2 der Doktorarbeit)', expect.stringMatching(/Listing 5\.6/)]);
  expect(german.map(([value]) => value)).toEqual(english.map(([value]) => value));
  expect([german[0][1], german.at(-1)[1]]).toEqual([WORDS.de.evGrammarToolbox, WORDS.de.evGrammarFile]);
});
