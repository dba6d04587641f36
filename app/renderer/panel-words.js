'use strict';
// Words of a panel that keeps its own en/de/fr catalogue (evolve, robot) and follows the app's
// language live. Elements opt in with data-<prefix>-i18n (text) and data-<prefix>-i18n-aria (accessible name).

/**
 * @param {Object<string, Object<string, string>>} catalogues language -> key -> text ('{name}' placeholders)
 * @param {{language: string}} i18n the app's i18n
 * @param {string} prefix the panel's attribute prefix, e.g. 'ev'
 */
function createPanelWords(catalogues, i18n, prefix) {
  const t = (key, vars = {}) => {
    const text = (catalogues[i18n.language] || catalogues.en)[key] ?? catalogues.en[key] ?? key;
    return typeof text === 'string' ? text.replace(/\{(\w+)\}/g, (_, name) => String(vars[name] ?? '')) : text;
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

module.exports = { createPanelWords };
