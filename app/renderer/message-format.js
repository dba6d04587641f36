'use strict';
// One message syntax for every catalogue text (app/renderer/msg/*.json): `{name}` puts a value in,
// and the ICU plural form `{n, plural, one {# behaviour} other {# behaviours}}` picks the words the
// language's own plural rules (Intl.PluralRules) ask for, `#` standing for the number.

const rulesCache = new Map();
function pluralRules(language) {
  if (!rulesCache.has(language)) rulesCache.set(language, new Intl.PluralRules(language));
  return rulesCache.get(language);
}

/** The end of the `{…}` group that opens at `start` (braces nest), or -1. */
function closingBrace(text, start) {
  let depth = 0;
  for (let i = start; i < text.length; i += 1) {
    if (text[i] === '{') depth += 1;
    else if (text[i] === '}' && --depth === 0) return i;
  }
  return -1;
}

/** `one {…} other {…}` (and `=0 {…}`) as a map from selector to its text. */
function pluralOptions(body) {
  const options = {};
  let i = 0;
  while (i < body.length) {
    const match = /^\s*(=\d+|zero|one|two|few|many|other)\s*\{/.exec(body.slice(i));
    if (!match) break;
    const open = i + match[0].length - 1;
    const close = closingBrace(body, open);
    if (close < 0) break;
    options[match[1]] = body.slice(open + 1, close);
    i = close + 1;
  }
  return options;
}

/**
 * @param {string} text a catalogue message
 * @param {Object} vars the values of its placeholders
 * @param {string} language for the plural rules
 */
function formatMessage(text, vars, language) {
  let out = '';
  let i = 0;
  while (i < text.length) {
    const open = text.indexOf('{', i);
    if (open < 0) return out + text.slice(i);
    out += text.slice(i, open);
    const close = closingBrace(text, open);
    if (close < 0) return out + text.slice(open);
    const inner = text.slice(open + 1, close);
    const plural = /^\s*(\w+)\s*,\s*plural\s*,([\s\S]*)$/.exec(inner);
    if (plural) {
      const count = Number(vars[plural[1]]);
      const options = pluralOptions(plural[2]);
      const chosen = options[`=${count}`] ?? options[pluralRules(language).select(count)] ?? options.other ?? '';
      out += formatMessage(chosen, vars, language).replace(/#/g, String(vars[plural[1]] ?? ''));
    } else {
      out += String(vars[inner.trim()] ?? '');
    }
    i = close + 1;
  }
  return out;
}

module.exports = { formatMessage };
