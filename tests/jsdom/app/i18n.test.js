'use strict';
const { createI18n, CATALOGUES } = require('../../../app/renderer/i18n');

describe('UI languages', () => {
  test('every language has every English message', () => {
    for (const [language, catalogue] of Object.entries(CATALOGUES)) {
      expect({ language, missing: Object.keys(CATALOGUES.en).filter((k) => !(k in catalogue)) }).toEqual({ language, missing: [] });
    }
  });

  test('relabels text, accessible names and tooltips', () => {
    document.body.innerHTML = '<button data-i18n-aria="run" aria-label="Run"><span data-i18n="run">Run</span></button><button data-i18n-title="seed"></button>';
    const i18n = createI18n('en');
    i18n.setLanguage('de');
    i18n.apply(document);
    const [run, seed] = document.querySelectorAll('button');
    expect(run.getAttribute('aria-label')).toBe('Start');
    expect(run.textContent).toBe('Start');
    expect(seed.title).toBe('Startwert');
    expect(document.documentElement.lang).toBe('de');
  });

  test('fills placeholders and refuses unknown languages', () => {
    const i18n = createI18n('fr');
    expect(i18n.t('finishedMsg', { steps: 12 })).toBe('Terminé : 12 pas.');
    expect(() => i18n.setLanguage('xx')).toThrow("unknown language 'xx'");
  });
});
