'use strict';
// The UI's own words in three languages. Elements name their message with data-i18n
// (text), data-i18n-aria (aria-label) and data-i18n-title (tooltip), so one call relabels
// the whole page. Blockly's words are switched by the editor.

const { CATALOGUES } = require('./catalogues');
const { formatMessage } = require('./message-format');

const LANGUAGES = Object.keys(CATALOGUES);

function createI18n(language = 'en') {
  let current = CATALOGUES[language] ? language : 'en';
  const t = (key, vars = {}) => {
    const text = CATALOGUES[current][key] ?? CATALOGUES.en[key] ?? key;
    return typeof text === 'string' ? formatMessage(text, vars, current) : text;
  };
  return {
    t,
    /** True when the catalogues have this message (some texts, e.g. shipped examples' titles, are optional). */
    has: (key) => key in CATALOGUES.en,
    get language() { return current; },
    setLanguage(next) {
      if (!CATALOGUES[next]) throw new Error(`unknown language '${next}'`);
      current = next;
    },
    /** Relabels every marked element under root. */
    apply(root) {
      if (root.documentElement) root.documentElement.lang = current;
      for (const el of root.querySelectorAll('[data-i18n]')) el.textContent = t(el.dataset.i18n);
      for (const el of root.querySelectorAll('[data-i18n-aria]')) el.setAttribute('aria-label', t(el.dataset.i18nAria));
      for (const el of root.querySelectorAll('[data-i18n-title]')) el.title = t(el.dataset.i18nTitle);
    },
  };
}

module.exports = { createI18n, LANGUAGES, CATALOGUES };
