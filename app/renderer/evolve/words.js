'use strict';
// The evolve panel's words: the ev… messages of the app's catalogues (app/renderer/msg/*.json,
// one system for every panel). Elements name them with data-ev-i18n (text) and data-ev-i18n-aria
// (aria-label); the language is the app's (i18n.language). A shipped grammar's title and
// description are evGrammarTitle:<stem> and evGrammarAbout:<stem>.
const { createPanelWords, catalogueSlice } = require('../panel-words');

const WORDS = catalogueSlice(/^ev[A-Z]/);

const grammarTitleKey = (stem) => `evGrammarTitle:${stem}`;
const grammarAboutKey = (stem) => `evGrammarAbout:${stem}`;
/** A shipped grammar's title and description in t's language; a grammar without words shows its stem. */
function grammarWords(stem, t) {
  return grammarTitleKey(stem) in WORDS.en ? { title: t(grammarTitleKey(stem)), about: t(grammarAboutKey(stem)) } : { title: stem, about: '' };
}

// Each expert field's label is the word evExpert<Field> (e.g. evExpertRuns for 'runs').
const expertLabelKey = (field) => `evExpert${field[0].toUpperCase()}${field.slice(1)}`;
// The label a form message names its field by: an expert field's, or the explore box's.
const fieldLabelKey = (field) => (field === 'samples' ? 'evSamples' : expertLabelKey(field));

/** @param {{language: string}} i18n the app's i18n (its language is followed live) */
function createEvolveWords(i18n) {
  return createPanelWords(i18n, 'ev');
}

/**
 * A settings.js FieldError as the form says it next to its field: its word in t's language,
 * naming the field by its label; English as settings.js wrote it when the form has no word for it.
 * @param {FieldError} err  @param {(key: string, vars?: Object) => string} t the panel's words
 */
function formErrorText(err, t) {
  if (!err.word || !(err.word.key in WORDS.en)) return err.message;
  const label = err.field && fieldLabelKey(err.field) in WORDS.en ? t(fieldLabelKey(err.field)) : '';
  return t(err.word.key, { ...err.word.vars, label });
}

module.exports = { createEvolveWords, formErrorText, expertLabelKey, grammarWords, WORDS };
