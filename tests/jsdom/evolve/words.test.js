'use strict';
// The panel speaks the app's three languages: every word in each, and the page relabels live.
const { createEvolveWords, WORDS } = require('../../../app/renderer/evolve/words');
const { PANEL_HTML } = require('../../../app/renderer/evolve/panel-markup');
const { DURATIONS } = require('../../../app/renderer/evolve/settings');

test('German and French have every English word, with the same placeholders', () => {
  const placeholders = (s) => (typeof s === 'string' ? (s.match(/\{\w+\}/g) || []).sort() : s.length);
  for (const language of ['de', 'fr']) {
    expect(Object.keys(WORDS[language]).sort()).toEqual(Object.keys(WORDS.en).sort());
    for (const [key, text] of Object.entries(WORDS.en)) expect([key, placeholders(WORDS[language][key])]).toEqual([key, placeholders(text)]);
  }
  expect(WORDS.en.evDurations).toHaveLength(DURATIONS.length);
});

test('every word the markup names exists, and apply() relabels in the current language', () => {
  document.body.innerHTML = PANEL_HTML;
  const keys = [...document.querySelectorAll('[data-ev-i18n]')].map((el) => el.dataset.evI18n);
  expect(keys.length).toBeGreaterThan(20);
  for (const key of keys) expect(WORDS.en).toHaveProperty(key);
  const i18n = { language: 'de' };
  const words = createEvolveWords(i18n);
  words.apply(document);
  expect(document.querySelector('[data-ev-i18n="evGoalReach"]').textContent).toBe('Das Ziel erreichen');
  i18n.language = 'fr';
  words.apply(document);
  expect(document.querySelector('[data-ev-i18n="evGoalReach"]').textContent).toBe('Atteindre le but');
  expect(words.t('evProgress', { generation: 3, run: 1, best: 7, left: 9 })).toBe('Génération 3 du tour 1 · meilleur 7 · encore environ 9 s');
});

test('every expert field is labelled and every accessible name is marked, in each language', () => {
  const { EXPERT_FIELDS } = require('../../../app/renderer/evolve/settings');
  const { expertLabelKey } = require('../../../app/renderer/evolve/words');
  document.body.innerHTML = PANEL_HTML;
  const i18n = { language: 'fr' };
  createEvolveWords(i18n).apply(document);
  for (const field of Object.keys(EXPERT_FIELDS)) {
    const label = document.querySelector(`#ev-${field}`).closest('label').querySelector('span');
    expect([field, label.textContent]).toEqual([field, WORDS.fr[expertLabelKey(field)]]);
  }
  // No element keeps an English-only accessible name: each aria-label follows a word.
  const unmarked = [...document.querySelectorAll('[aria-label]:not([data-ev-i18n-aria])')].map((el) => el.getAttribute('aria-label'));
  expect(unmarked).toEqual([]);
  expect(document.querySelector('#ev-progress').getAttribute('aria-label')).toBe('Progression');
});
