'use strict';
// Words of a panel (evolve, robot) that follows the app's language live. They are messages of the
// app's one set of catalogues (app/renderer/msg/*.json), formatted like every other message
// (message-format.js: placeholders and plural rules). Elements opt in with data-<prefix>-i18n
// (text) and data-<prefix>-i18n-aria (accessible name).
const { CATALOGUES } = require('./catalogues');
const { formatMessage } = require('./message-format');

/**
 * @param {{language: string}} i18n the app's i18n (only its language is read)
 * @param {string} prefix the panel's attribute prefix, e.g. 'ev'
 */
function createPanelWords(i18n, prefix) {
  const t = (key, vars = {}) => {
    const language = CATALOGUES[i18n.language] ? i18n.language : 'en';
    const text = CATALOGUES[language][key] ?? CATALOGUES.en[key] ?? key;
    return typeof text === 'string' ? formatMessage(text, vars, language) : text;
  };
  const textAttr = `data-${prefix}-i18n`;
  const ariaAttr = `data-${prefix}-i18n-aria`;
  return {
    t,
    apply(root) {
      for (const el of root.querySelectorAll(`[${textAttr}]`)) el.textContent = t(el.getAttribute(textAttr));
      for (const el of root.querySelectorAll(`[${ariaAttr}]`)) el.setAttribute('aria-label', t(el.getAttribute(ariaAttr)));
    },
  };
}

/** The messages whose keys match `pattern`, per language (a panel's part of the catalogues). */
function catalogueSlice(pattern) {
  return Object.fromEntries(Object.entries(CATALOGUES).map(([language, catalogue]) => [
    language, Object.fromEntries(Object.entries(catalogue).filter(([key]) => pattern.test(key))),
  ]));
}

module.exports = { createPanelWords, catalogueSlice };
