'use strict';
// Our block strings per language, and the switch that loads them together with Blockly's
// own translations of its built-in blocks and menus.
const OURS = {
  en: require('./msg/en.json'),
  de: require('./msg/de.json'),
  fr: require('./msg/fr.json'),
};
// Static requires (not a computed path) so the renderer's bundler can see every file.
const BLOCKLY = {
  en: () => require('blockly/msg/en'),
  de: () => require('blockly/msg/de'),
  fr: () => require('blockly/msg/fr'),
};

// Blockly 13's own de/fr files leave its newer screen-reader and workspace labels in English
// ("Zoom in", "Blocks workspace."); our translations of those, laid over Blockly's own.
const BLOCKLY_LEFTOVERS = {
  en: {},
  de: require('./msg/blockly-de.json'),
  fr: require('./msg/blockly-fr.json'),
};

const LOCALES = Object.keys(OURS);

function checkLocale(locale) {
  if (!OURS[locale]) throw new Error(`unsupported language '${locale}' (expected one of ${LOCALES.join(', ')})`);
}

/** Our messages for a locale (keys without the BKY_ prefix), English filling any gap. */
function ourMessages(locale = 'en') {
  checkLocale(locale);
  return { ...OURS.en, ...OURS[locale] };
}

/** Blockly's own messages in a locale, with the labels its file leaves in English translated by us. */
function blocklyMessages(locale) {
  return { ...BLOCKLY.en(), ...BLOCKLY[locale](), ...BLOCKLY_LEFTOVERS[locale] };
}

/**
 * Switches Blockly to a language: its own messages, then ours. Blocks already on a
 * workspace keep their old labels until reloaded (see switchLanguage in blocks/index.js).
 */
function setLocale(Blockly, locale) {
  checkLocale(locale);
  Blockly.setLocale(blocklyMessages(locale));
  Object.assign(Blockly.Msg, ourMessages(locale));
}

/** A message with its %{BKY_…} references and %1-style placeholders resolved in a locale. */
function translate(text, locale) {
  const messages = ourMessages(locale);
  const core = blocklyMessages(locale);
  return text.replace(/%\{BKY_([A-Z0-9_]+)\}/g, (whole, key) => messages[key] ?? core[key] ?? whole);
}

/**
 * A colour's name in a locale ('sky' → 'sky blue', 'Himmelblau', 'bleu ciel'): the blocks' colour
 * words are the one table of colour names, so every drop-down of colours says what the blocks say.
 */
function colourName(name, locale) {
  return ourMessages(OURS[locale] ? locale : 'en')[`EVOBOT_COLOUR_${name.toUpperCase()}`] ?? name;
}

module.exports = { LOCALES, ourMessages, blocklyMessages, setLocale, translate, colourName };
